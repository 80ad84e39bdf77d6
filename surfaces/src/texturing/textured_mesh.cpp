#include "texgen/surfaces/texturing/textured_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "texgen/core/error.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/io/export.hpp"
#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json atlas_json(const AtlasReport& r) {
  return {{"charts", r.charts},
          {"triangles", r.triangles},
          {"flipped_triangles", r.flipped_triangles},
          {"l2_stretch", r.l2_stretch},
          {"packing_efficiency", r.packing_efficiency},
          {"seam_length", r.seam_length},
          {"texels_per_unit", r.texels_per_unit},
          {"map_size", r.map_size},
          {"splits", r.splits},
          {"merges", r.merges},
          {"seconds", r.seconds}};
}

nlohmann::json repair_json(const RepairReport& r) {
  return {{"welded_vertices", r.welded_vertices},
          {"removed_degenerate_faces", r.removed_degenerate_faces},
          {"removed_duplicate_faces", r.removed_duplicate_faces},
          {"removed_unreferenced_vertices", r.removed_unreferenced_vertices},
          {"non_manifold_faces", r.non_manifold_faces}};
}

nlohmann::json displacement_json(const DisplaceReport& r) {
  return {{"input_triangles", r.input_triangles},
          {"output_triangles", r.output_triangles},
          {"criterion_splits", r.criterion_splits},
          {"conformity_splits", r.conformity_splits},
          {"target_edge_length", r.target_edge_length},
          {"tolerance", r.tolerance},
          {"max_error_estimate", r.max_error_estimate},
          {"unrefined_area_fraction", r.unrefined_area_fraction},
          {"triangle_budget_reached", r.triangle_budget_reached},
          {"reason", r.reason}};
}

/// Bilinear lookup of a 3-channel float map at uv (origin bottom-left, texel centres at
/// (i + 0.5) / size, clamped at the edges).
glm::vec3 sample_map(const OIIO::ImageBuf& map, double u, double v) {
  const int w = map.spec().width, h = map.spec().height;
  const double x = std::clamp(u * w - 0.5, 0.0, static_cast<double>(w - 1));
  const double y = std::clamp((1.0 - v) * h - 0.5, 0.0, static_cast<double>(h - 1));
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* pixels = static_cast<const float*>(map.localpixels());
  const auto at = [&](int i, int j) {
    const float* p = pixels + 3 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                                   static_cast<std::size_t>(i));
    return glm::vec3(p[0], p[1], p[2]);
  };
  return (at(x0, y0) * (1.0f - fx) + at(x1, y0) * fx) * (1.0f - fy) +
         (at(x0, y1) * (1.0f - fx) + at(x1, y1) * fx) * fy;
}

std::vector<glm::vec3> vertex_colors(const TexturedMesh& textured) {
  const TriMesh& mesh = textured.mesh.mesh;
  std::vector<glm::vec3> colors(mesh.n_vertices(), glm::vec3(0.0f));
  std::vector<bool> done(mesh.n_vertices(), false);
  for (const auto fh : mesh.faces()) {
    for (const auto heh : mesh.fh_range(fh)) {
      const auto vh = mesh.to_vertex_handle(heh);
      const auto i = static_cast<std::size_t>(vh.idx());
      if (done[i]) continue;
      const auto& uv = mesh.texcoord2D(heh);
      colors[i] = sample_map(textured.bake.set.basecolor, uv[0], uv[1]);
      done[i] = true;
    }
  }
  return colors;
}

}  // namespace

MeshFormat parse_mesh_format(const std::string& name) {
  if (name == "obj") return MeshFormat::obj;
  if (name == "gltf") return MeshFormat::gltf;
  if (name == "ply") return MeshFormat::ply;
  throw core::Error("mesh format '" + name + "'", "unknown; valid formats: obj, gltf, ply");
}

const char* mesh_format_extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::obj:
      return ".obj";
    case MeshFormat::gltf:
      return ".gltf";
    case MeshFormat::ply:
      return ".ply";
  }
  return "";
}

ObjectFrame unit_object_frame(const SurfaceMesh& mesh) {
  const MeshInfo info = inspect(mesh);
  const glm::dvec3 size = info.bbox_max - info.bbox_min;
  const double largest = std::max({size.x, size.y, size.z});
  ObjectFrame frame;
  frame.origin = 0.5 * (info.bbox_min + info.bbox_max);
  frame.scale = largest > 0.0 && std::isfinite(largest) ? 1.0 / largest : 1.0;
  return frame;
}

TexturedMesh texture_mesh(SurfaceMesh mesh, const core::Field& field,
                          const TexturedMeshOptions& options, int threads,
                          core::Progress& progress) {
  TexturedMesh out;
  out.repair = repair(mesh, options.repair);
  if (!mesh.has_uvs || options.reuv) {
    const auto start = std::chrono::steady_clock::now();
    AtlasOptions atlas_options = options.atlas;
    atlas_options.map_size = options.bake.size;
    out.atlas = build_atlas(mesh, atlas_options, core::Progress::silent());
    out.atlas_seconds = seconds_since(start);
  }
  // build_atlas() reports measure_atlas() of the uvs it wrote: measure only imported uvs.
  out.uv_layout = out.atlas ? *out.atlas : measure_atlas(mesh, options.bake.size);

  auto start = std::chrono::steady_clock::now();
  out.bake = bake_atlas(field, mesh, options.bake, threads, progress);
  out.bake_seconds = seconds_since(start);

  nlohmann::json& manifest = out.bake.set.manifest;
  manifest["mesh"] = {{"source", mesh.source},
                      {"format", mesh.format},
                      {"vertices", mesh.mesh.n_vertices()},
                      {"faces", mesh.mesh.n_faces()}};
  manifest["repair"] = repair_json(out.repair);
  if (out.atlas) manifest["atlas"] = atlas_json(*out.atlas);
  manifest["uv_layout"] = atlas_json(out.uv_layout);

  if (options.displace) {
    start = std::chrono::steady_clock::now();
    DisplaceReport report;
    out.mesh = displace_mesh(mesh, out.bake.set.height, options.displacement, &report);
    out.displace_seconds = seconds_since(start);
    out.displacement = report;
    manifest["displacement"] = displacement_json(report);
  } else {
    out.mesh = std::move(mesh);
  }
  manifest["timings_ms"]["atlas"] = 1e3 * out.atlas_seconds;
  manifest["timings_ms"]["displace"] = 1e3 * out.displace_seconds;
  return out;
}

void stage_textured_mesh(const TexturedMesh& textured, MeshFormat format, const std::string& stem,
                         core::StagedFiles& staged, MtlFlavour mtl_flavour,
                         const core::TextureSetWriteOptions& write) {
  const core::TextureSet& set = textured.bake.set;
  core::stage_texture_set(set, staged, write);
  MaterialFiles material = material_for_texture_set(set.name, set.height_amplitude);
  material.name = set.name;
  switch (format) {
    case MeshFormat::obj:
      stage_obj(textured.mesh, material, stem, staged, mtl_flavour);
      break;
    case MeshFormat::gltf:
      stage_gltf(textured.mesh, material, stem, staged);
      break;
    case MeshFormat::ply:
      stage_ply(textured.mesh, vertex_colors(textured), stem, staged);
      break;
  }
}

void record_mesh_file(nlohmann::json& manifest, MeshFormat format, const std::string& stem,
                      MtlFlavour mtl_flavour) {
  manifest["mesh_file"] = stem + mesh_format_extension(format);
  if (format == MeshFormat::obj) manifest["mtl_flavour"] = mtl_flavour_name(mtl_flavour);
}

}  // namespace texgen::surfaces
