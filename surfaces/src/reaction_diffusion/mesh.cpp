// Growing a system on a remeshed surface and sampling it back on the original one.

#include "texgen/surfaces/reaction_diffusion/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/closest_point/surface_locator.hpp"
#include "texgen/surfaces/direction_field/direction_field.hpp"
#include "texgen/surfaces/laplacian/anisotropic_laplacian.hpp"
#include "texgen/surfaces/laplacian/cotan_laplacian.hpp"
#include "texgen/surfaces/laplacian/max_eigenvalue.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::surfaces::rd {
namespace {

glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (const auto f : mesh.faces()) {
    glm::dvec3 p[3];
    int k = 0;
    for (const auto v : mesh.fv_range(f)) p[k++] = to_glm(mesh.point(v));
    area += 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
  }
  return area;
}

/// Per-vertex gradient of t (object units⁻¹): area-weighted mean of the faces' gradients.
std::vector<glm::dvec3> vertex_gradients(const TriMesh& mesh, const std::vector<float>& t) {
  std::vector<glm::dvec3> gradient(mesh.n_vertices(), glm::dvec3(0.0));
  std::vector<double> weight(mesh.n_vertices(), 0.0);
  for (const auto f : mesh.faces()) {
    int idx[3], k = 0;
    for (const auto v : mesh.fv_range(f)) idx[k++] = v.idx();
    const glm::dvec3 p0 = to_glm(mesh.point(TriMesh::VertexHandle(idx[0])));
    const glm::dvec3 p1 = to_glm(mesh.point(TriMesh::VertexHandle(idx[1])));
    const glm::dvec3 p2 = to_glm(mesh.point(TriMesh::VertexHandle(idx[2])));
    const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
    const double twice_area = glm::length(n);
    if (!(twice_area > 0.0)) continue;
    const glm::dvec3 unit = n / twice_area;
    // ∇t = Σ t_i (n × e_i) / (2A), e_i the edge opposite vertex i.
    const glm::dvec3 g = (static_cast<double>(t[idx[0]]) * glm::cross(unit, p2 - p1) +
                          static_cast<double>(t[idx[1]]) * glm::cross(unit, p0 - p2) +
                          static_cast<double>(t[idx[2]]) * glm::cross(unit, p1 - p0)) /
                         twice_area;
    for (int i : idx) gradient[i] += 0.5 * twice_area * g, weight[i] += 0.5 * twice_area;
  }
  for (std::size_t i = 0; i < gradient.size(); ++i) {
    if (weight[i] > 0.0) gradient[i] /= weight[i];
  }
  return gradient;
}

class MeshField final : public core::Field {
 public:
  MeshField(const MeshPattern& grown, const System& system, double largest_extent)
      : locator_(grown.simulation),
        t_(grown.pattern.t),
        gradient_(vertex_gradients(grown.simulation, grown.pattern.t)),
        ramp_(system.color_ramp),
        amplitude_(static_cast<float>(system.height_amplitude * largest_extent)),
        name_("rd:" + system.name),
        parameters_(system.parameters) {}

  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    for (std::size_t s = 0; s < samples.size(); ++s) {
      const SurfacePoint hit = locator_.closest(samples[s].position);
      const auto corners = locator_.face_vertices(hit.face);
      double t = 0.0;
      glm::dvec3 g(0.0);
      for (int k = 0; k < 3; ++k) {
        t += hit.barycentric[k] * static_cast<double>(t_[corners[k]]);
        g += hit.barycentric[k] * gradient_[corners[k]];
      }
      t = std::clamp(t, 0.0, 1.0);
      core::FieldSample& o = out[s];
      o.color = ramp_.evaluate(static_cast<float>(t));
      o.height = amplitude_ * static_cast<float>(2.0 * t - 1.0);
      o.height_gradient = glm::vec3(2.0 * static_cast<double>(amplitude_) * g);
    }
  }
  float height_amplitude() const override { return amplitude_; }
  std::string generator() const override { return name_; }
  nlohmann::json parameters() const override { return parameters_; }

 private:
  SurfaceLocator locator_;
  std::vector<float> t_;
  std::vector<glm::dvec3> gradient_;
  procedural::ColorRamp ramp_;
  float amplitude_;
  std::string name_;
  nlohmann::json parameters_;
};

/// mean_curvature_magnitude() when a variation asks for curvature, else empty.
std::vector<double> mean_curvature_if_asked(const TriMesh& mesh, const System& system) {
  bool asked = false;
  for (const ParameterVariation& v : system.variations) {
    asked = asked || v.source == VariationSource::curvature;
  }
  return asked ? mean_curvature_magnitude(mesh) : std::vector<double>{};
}

/// A stiffness and mass in object units as the operator in pattern units.
DiffusionOperator pattern_operator(const CotanLaplacian& laplacian, double pattern_per_object) {
  // Pattern units: the cotan weights are scale-free; areas scale by k², eigenvalues by 1/k².
  const double k2 = pattern_per_object * pattern_per_object;
  DiffusionOperator op;
  op.stiffness = laplacian.stiffness;
  op.mass = laplacian.mass * k2;
  for (Eigen::Index i = 0; i < op.mass.size(); ++i) {
    if (!(op.mass[i] > 0.0)) op.mass[i] = 1.0;  // an empty row: the vertex does not diffuse
  }
  op.max_eigenvalue = estimate_max_eigenvalue(laplacian) / k2;
  return op;
}

}  // namespace

std::vector<double> mean_curvature_magnitude(const TriMesh& mesh) {
  const CotanLaplacian laplacian = build_cotan_laplacian(mesh);
  Eigen::MatrixX3d x(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    x.row(v.idx()) << p[0], p[1], p[2];
  }
  const Eigen::MatrixX3d lx = laplacian.stiffness * x;
  std::vector<double> h(mesh.n_vertices(), 0.0);
  for (Eigen::Index i = 0; i < lx.rows(); ++i) {
    if (laplacian.mass[i] > 0.0)
      h[static_cast<std::size_t>(i)] = lx.row(i).norm() / (2.0 * laplacian.mass[i]);
  }
  return h;
}

DiffusionOperator mesh_diffusion_operator(const TriMesh& simulation, double pattern_per_object,
                                          LaplacianReport* report) {
  const CotanLaplacian laplacian = build_cotan_laplacian(simulation);
  if (report != nullptr) *report = laplacian.report;
  return pattern_operator(laplacian, pattern_per_object);
}

DiffusionOperator anisotropic_mesh_operator(const TriMesh& simulation, double pattern_per_object,
                                            const System& system, LaplacianReport* report,
                                            nlohmann::json* field_report) {
  DirectionFieldOptions options;
  options.symmetry = 2;  // a pattern's stretch has no orientation: a line field
  if (system.direction == "curvature") {
    options.guide = DirectionGuide::curvature;
  } else {
    options.axis = system.direction == "x"   ? glm::dvec3(1.0, 0.0, 0.0)
                   : system.direction == "z" ? glm::dvec3(0.0, 0.0, 1.0)
                                             : glm::dvec3(0.0, 1.0, 0.0);
  }
  DirectionField field = build_direction_field(simulation, options);
  // Per face, the corners' lines with the signs of the first corner's.
  std::vector<glm::dvec3> face_directions(simulation.n_faces(), glm::dvec3(0.0));
  for (const TriMesh::FaceHandle f : simulation.faces()) {
    if (simulation.status(f).deleted()) continue;
    glm::dvec3 sum(0.0), first(0.0);
    for (const TriMesh::VertexHandle v : simulation.fv_range(f)) {
      const glm::dvec3 d = field.direction[static_cast<std::size_t>(v.idx())];
      if (first == glm::dvec3(0.0)) first = d;
      sum += glm::dot(d, first) < 0.0 ? -d : d;
    }
    face_directions[static_cast<std::size_t>(f.idx())] = sum;
  }
  field.direction.clear();
  if (field_report != nullptr) *field_report = field.to_json();
  const CotanLaplacian laplacian =
      build_anisotropic_laplacian(simulation, face_directions, system.anisotropy, 1.0);
  if (report != nullptr) *report = laplacian.report;
  return pattern_operator(laplacian, pattern_per_object);
}

std::vector<Eigen::Vector3d> pattern_positions(const TriMesh& simulation,
                                               double pattern_per_object) {
  std::vector<Eigen::Vector3d> positions(simulation.n_vertices());
  for (const auto v : simulation.vertices()) {
    const auto& p = simulation.point(v);
    positions[static_cast<std::size_t>(v.idx())] =
        Eigen::Vector3d(p[0], p[1], p[2]) * pattern_per_object;
  }
  return positions;
}

namespace {

/// The simulation mesh's edge in object units: λ / edges_per_wavelength, in pattern units
/// scaled by `pattern_per_object`. What grow_on_mesh remeshes to and the plan estimates.
double simulation_target_edge(const System& system, double pattern_per_object) {
  return resolution_wavelength(system) / system.edges_per_wavelength / pattern_per_object;
}

}  // namespace

double planned_simulation_vertices(const SurfaceMesh& mesh, const System& system) {
  const double pattern_per_object = system.domain * unit_object_frame(mesh).scale;
  return estimated_remesh_vertices(mesh.mesh, simulation_target_edge(system, pattern_per_object));
}

MeshPattern grow_on_mesh(const SurfaceMesh& mesh, const System& system, int threads,
                         core::Progress& progress) {
  if (mesh.mesh.n_faces() == 0) {
    throw core::Error("rd:" + system.name + " on " + mesh.source, "the mesh has no faces");
  }
  MeshPattern out;
  const ObjectFrame frame = unit_object_frame(mesh);
  out.pattern_per_object = system.domain * frame.scale;
  const double wavelength = resolution_wavelength(system);
  const double area = surface_area(mesh.mesh) * out.pattern_per_object * out.pattern_per_object;
  if (!(area >= hexagonal_spot_area(wavelength))) {
    throw core::Error("rd:" + system.name + " on " + mesh.source,
                      "the surface (" + std::to_string(area) +
                          " pattern units²) is smaller than one wavelength's cell (" +
                          std::to_string(hexagonal_spot_area(wavelength)) +
                          "); raise domain or lower the wavelength");
  }
  out.target_edge = simulation_target_edge(system, out.pattern_per_object);
  RemeshResult remeshed = remesh_to_edge_length(mesh.mesh, out.target_edge);
  out.simulation = std::move(remeshed.mesh);
  out.remesh = remeshed.report;
  const DiffusionOperator op =
      system.anisotropy == 1.0
          ? mesh_diffusion_operator(out.simulation, out.pattern_per_object, &out.laplacian)
          : anisotropic_mesh_operator(out.simulation, out.pattern_per_object, system,
                                      &out.laplacian, &out.direction);
  const std::vector<Eigen::Vector3d> positions =
      pattern_positions(out.simulation, out.pattern_per_object);
  out.pattern = grow_pattern(system, op, positions, threads, progress,
                             mean_curvature_if_asked(out.simulation, system));
  return out;
}

int count_mesh_regions(const MeshPattern& grown, float level) {
  const TriMesh& mesh = grown.simulation;
  const auto& t = grown.pattern.t;
  std::vector<int> parent(mesh.n_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      x = parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    }
    return x;
  };
  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const int u = mesh.from_vertex_handle(h).idx(), v = mesh.to_vertex_handle(h).idx();
    if (t[static_cast<std::size_t>(u)] > level && t[static_cast<std::size_t>(v)] > level) {
      parent[static_cast<std::size_t>(find(u))] = find(v);
    }
  }
  int regions = 0;
  for (std::size_t v = 0; v < parent.size(); ++v) {
    regions += (t[v] > level && find(static_cast<int>(v)) == static_cast<int>(v)) ? 1 : 0;
  }
  return regions;
}

double predicted_spot_count(const MeshPattern& grown) {
  const double k = grown.pattern_per_object;
  return surface_area(grown.simulation) * k * k / hexagonal_spot_area(grown.pattern.wavelength);
}

std::unique_ptr<core::Field> make_mesh_field(const MeshPattern& grown, const System& system,
                                             double largest_extent) {
  return std::make_unique<MeshField>(grown, system, largest_extent);
}

nlohmann::json MeshPattern::to_json() const {
  nlohmann::json j = pattern.to_json();
  nlohmann::json laplacian_json;
  surfaces::to_json(laplacian_json, laplacian);
  j["input_vertices"] = remesh.input_vertices;
  j["simulation_vertices"] = remesh.output_vertices;
  j["wavelength_object_units"] = pattern.wavelength / pattern_per_object;
  j["pattern_units_per_object_unit"] = pattern_per_object;
  j["target_edge"] = target_edge;
  j["edges_per_wavelength"] = pattern.wavelength / pattern_per_object / remesh.mean_edge;
  j["remesh"] = remesh.to_json();
  j["laplacian"] = laplacian_json;
  if (!direction.is_null()) j["direction_field"] = direction;
  return j;
}

}  // namespace texgen::surfaces::rd
