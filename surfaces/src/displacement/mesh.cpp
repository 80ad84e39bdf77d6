// displace_mesh(): input checks, derived limits, refinement, the move along the normals and
// the report.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "displacement/map_sampler.hpp"
#include "displacement/refiner.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/displacement/displaced_mesh.hpp"

namespace texgen::surfaces {

namespace {

using detail::RefineTriangle;
using detail::RefineVertex;

struct RefineInput {
  std::vector<RefineVertex> vertices;
  std::vector<RefineTriangle> triangles;
  std::vector<double> areas;  // per input triangle, object units^2
};

glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

RefineVertex refine_vertex(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  RefineVertex v;
  v.position = to_glm(mesh.point(vh));
  const auto& n = mesh.normal(vh);
  const glm::dvec3 normal(n[0], n[1], n[2]);
  const double length = glm::length(normal);
  v.normal = length > 0.0 && std::isfinite(length) ? normal / length : glm::dvec3(0, 0, 1);
  return v;
}

// The mesh's used vertices (in index order, so a mesh without isolated or deleted vertices
// keeps its vertex indices) and its triangles.
RefineInput gather(const SurfaceMesh& surface) {
  const TriMesh& mesh = surface.mesh;
  RefineInput in;
  std::vector<std::uint32_t> index(mesh.n_vertices(), 0);
  for (const auto vh : mesh.vertices()) {
    if (mesh.is_isolated(vh)) continue;
    index[static_cast<std::size_t>(vh.idx())] = static_cast<std::uint32_t>(in.vertices.size());
    in.vertices.push_back(refine_vertex(mesh, vh));
  }
  for (const auto fh : mesh.faces()) {
    RefineTriangle tri;
    std::size_t k = 0;
    for (const auto heh : mesh.fh_range(fh)) {
      tri.v[k] = index[static_cast<std::size_t>(mesh.to_vertex_handle(heh).idx())];
      const auto& t = mesh.texcoord2D(heh);
      tri.uv[k] = {t[0], t[1]};
      ++k;
    }
    tri.origin = static_cast<std::uint32_t>(in.triangles.size());
    const glm::dvec3 p0 = in.vertices[tri.v[0]].position;
    in.areas.push_back(0.5 * glm::length(glm::cross(in.vertices[tri.v[1]].position - p0,
                                                    in.vertices[tri.v[2]].position - p0)));
    in.triangles.push_back(tri);
  }
  return in;
}

// Area-weighted mean object-space size of one texel over the faces with proper uvs.
double texel_size(const RefineInput& in, int width, int height) {
  double weighted = 0.0, total = 0.0;
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    const auto& uv = in.triangles[t].uv;
    const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
    const double texels = 0.5 * std::abs(d1.x * d2.y - d2.x * d1.y) * width * height;
    if (!(texels > 1e-12) || !(in.areas[t] > 0.0)) continue;
    weighted += in.areas[t] * std::sqrt(in.areas[t] / texels);
    total += in.areas[t];
  }
  if (!(total > 0.0)) {
    throw core::Error("displaced mesh",
                      "no face has both area and uv area, so the map's texel "
                      "size is unknown: give target_edge_length");
  }
  return weighted / total;
}

double bbox_diagonal(const std::vector<RefineVertex>& vertices) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const RefineVertex& v : vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  return glm::length(hi - lo);
}

void check(const SurfaceMesh& mesh, const DisplaceOptions& options) {
  const std::string what = "displaced mesh of " + (mesh.source.empty() ? "mesh" : mesh.source);
  if (!mesh.has_uvs) {
    throw core::Error(what,
                      "the mesh has no uvs to look the displacement map up with: give it "
                      "a uv atlas first");
  }
  if (!(options.target_edge_length >= 0.0) || !std::isfinite(options.target_edge_length)) {
    throw core::Error(what, "target_edge_length must be finite and >= 0 (0 = one texel)");
  }
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance)) {
    throw core::Error(what, "tolerance must be finite and >= 0 (0 = 1e-3 of the diagonal)");
  }
  if (options.max_triangles < 1) throw core::Error(what, "max_triangles must be >= 1");
}

// One displacement per vertex: the mean of the map at the vertex's distinct corner uvs.
std::vector<double> vertex_displacements(const detail::Refiner& refiner,
                                         const detail::DisplacementSampler& map) {
  const auto& vertices = refiner.vertices();
  std::vector<std::vector<glm::dvec2>> uvs(vertices.size());
  for (const RefineTriangle& tri : refiner.triangles()) {
    for (std::size_t k = 0; k < 3; ++k) {
      auto& list = uvs[tri.v[k]];
      if (std::find(list.begin(), list.end(), tri.uv[k]) == list.end()) list.push_back(tri.uv[k]);
    }
  }
  std::vector<double> out(vertices.size(), 0.0);
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    double sum = 0.0;
    for (const glm::dvec2& uv : uvs[v]) sum += map.sample(uv);
    if (!uvs[v].empty()) out[v] = sum / static_cast<double>(uvs[v].size());
  }
  return out;
}

std::string format_number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string reason_text(const DisplaceReport& r) {
  std::string text = std::to_string(r.input_triangles) + " -> " +
                     std::to_string(r.output_triangles) + " triangles: ";
  if (r.triangle_budget_reached) {
    text += "stopped at the triangle budget before every triangle was <= " +
            format_number(r.target_edge_length) + " or within " + format_number(r.tolerance);
  } else {
    text += "triangles split until their longest edge <= " + format_number(r.target_edge_length) +
            " or the map deviates <= " + format_number(r.tolerance) + " from linear";
  }
  text += " (" + std::to_string(r.criterion_splits) + " splits, " +
          std::to_string(r.conformity_splits) + " more to stay conforming); " +
          format_number(100.0 * r.unrefined_area_fraction) +
          "% of the surface needed no refinement; largest remaining deviation " +
          format_number(r.max_error_estimate);
  return text;
}

}  // namespace

SurfaceMesh displace_mesh(const SurfaceMesh& mesh, const OIIO::ImageBuf& displacement,
                          const DisplaceOptions& options, DisplaceReport* report) {
  check(mesh, options);
  const detail::DisplacementSampler map(displacement, options.repeat);
  RefineInput in = gather(mesh);
  if (in.triangles.empty()) {
    throw core::Error("displaced mesh of " + mesh.source, "the mesh has no faces");
  }
  DisplaceReport r;
  r.input_triangles = in.triangles.size();
  r.target_edge_length = options.target_edge_length > 0.0
                             ? options.target_edge_length
                             : texel_size(in, map.width(), map.height());
  r.tolerance = options.tolerance > 0.0 ? options.tolerance : 1e-3 * bbox_diagonal(in.vertices);
  const std::vector<double> areas = std::move(in.areas);

  detail::Refiner refiner(std::move(in.vertices), std::move(in.triangles), map,
                          {r.target_edge_length, r.tolerance, options.max_triangles});
  refiner.run();

  const std::vector<double> offsets = vertex_displacements(refiner, map);
  RawMesh raw;
  raw.source = mesh.source;
  raw.format = mesh.format;
  raw.positions.reserve(refiner.vertices().size());
  for (std::size_t v = 0; v < refiner.vertices().size(); ++v) {
    const RefineVertex& vertex = refiner.vertices()[v];
    raw.positions.push_back(vertex.position + vertex.normal * offsets[v]);
  }
  for (std::uint32_t t = 0; t < refiner.triangles().size(); ++t) {
    const RefineTriangle& tri = refiner.triangles()[t];
    raw.add_face(std::span<const std::uint32_t>(tri.v), std::span<const glm::dvec2>(tri.uv));
    r.max_error_estimate = std::max(r.max_error_estimate, refiner.deviation(t));
  }
  double unrefined = 0.0, total = 0.0;
  for (std::size_t t = 0; t < areas.size(); ++t) {
    total += areas[t];
    if (!refiner.refined_origins()[t]) unrefined += areas[t];
  }
  r.unrefined_area_fraction = total > 0.0 ? unrefined / total : 1.0;
  r.output_triangles = refiner.triangles().size();
  r.criterion_splits = refiner.criterion_splits();
  r.conformity_splits = refiner.conformity_splits();
  r.triangle_budget_reached = refiner.budget_reached();
  r.reason = reason_text(r);
  if (report != nullptr) *report = r;
  return build_surface_mesh(raw);
}

}  // namespace texgen::surfaces
