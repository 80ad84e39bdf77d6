#include "texgen/surfaces/laplacian/anisotropic_laplacian.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "laplacian/assembly.hpp"
#include "laplacian/intrinsic_triangulation.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces {

namespace {

/// A projected direction shorter than this fraction of the given one is treated as none.
constexpr double kMinProjectedDirection = 1e-12;

void check_diffusivity(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw core::Error(std::string("anisotropic laplacian: ") + name,
                      std::to_string(value) + " must be finite and >= 0");
  }
}

/// The in-plane diffusion tensor of one face, applied as a bilinear form to gradients
/// (which lie in the face plane, so the -n nᵀ part is implicit).
struct FaceTensor {
  glm::dvec3 t{0.0};
  double along = 0.0, across = 0.0;  // isotropic when t == 0: along = across
  double operator()(const glm::dvec3& g, const glm::dvec3& h) const {
    const double tg = glm::dot(t, g), th = glm::dot(t, h);
    return along * tg * th + across * (glm::dot(g, h) - tg * th);
  }
};

FaceTensor face_tensor(const glm::dvec3& direction, const glm::dvec3& normal, double along,
                       double across) {
  const glm::dvec3 projected = direction - glm::dot(direction, normal) * normal;
  const double given = glm::length(direction), kept = glm::length(projected);
  if (!std::isfinite(given) || !std::isfinite(kept) || !(kept > kMinProjectedDirection * given)) {
    const double mean = 0.5 * (along + across);
    return {glm::dvec3(0.0), mean, mean};
  }
  return {projected / kept, along, across};
}

glm::dvec3 position(const TriMesh& mesh, int vertex) {
  const auto& p = mesh.point(TriMesh::VertexHandle(vertex));
  return {p[0], p[1], p[2]};
}

}  // namespace

CotanLaplacian build_anisotropic_laplacian(const TriMesh& mesh,
                                           std::span<const glm::dvec3> face_directions,
                                           double along, double across) {
  using namespace laplacian_detail;
  if (face_directions.size() != mesh.n_faces()) {
    throw core::Error("anisotropic laplacian: face directions",
                      std::to_string(face_directions.size()) + " given, the mesh has " +
                          std::to_string(mesh.n_faces()) + " faces (one per face handle)");
  }
  check_diffusivity(along, "along");
  check_diffusivity(across, "across");
  // The unflipped intrinsic triangulation decides which faces are usable (live, not
  // degenerate) exactly as the cotan operator does, and gives the masses.
  const IntrinsicTriangulation t = make_intrinsic_triangulation(mesh);
  LaplacianReport report;
  report.method = "anisotropic";
  report.faces = t.used_faces;
  report.degenerate_faces = t.degenerate_faces;

  EdgeWeights weights(t.length.size());
  for (std::size_t f = 0; f < t.face_halfedge.size(); ++f) {
    const int h0 = t.face_halfedge[f];
    if (h0 < 0) continue;
    const std::array<int, 3> hs{h0, t.next[h0], t.next[t.next[h0]]};
    std::array<glm::dvec3, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = position(mesh, t.tail[hs[i]]);
    const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double double_area = glm::length(cross);
    const glm::dvec3 normal = cross / double_area;
    const FaceTensor tensor = face_tensor(face_directions[f], normal, along, across);
    // n × (edge opposite corner i, counter-clockwise) = 2 area ∇φ_i.
    std::array<glm::dvec3, 3> g;
    for (int i = 0; i < 3; ++i) g[i] = glm::cross(normal, p[(i + 2) % 3] - p[(i + 1) % 3]);
    // K_ij = -area ∇φ_iᵀ D ∇φ_j = -gᵢᵀ D gⱼ / (4 area) = -gᵢᵀ D gⱼ / (2 · double_area).
    const double factor = -1.0 / (2.0 * double_area);
    double scale = 0.0;
    for (int i = 0; i < 3; ++i) scale += 0.5 * std::abs(factor * tensor(g[i], g[i]));
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;  // hs[i] runs from corner i to corner j
      weights.add(static_cast<std::size_t>(hs[i] / 2), t.tail[hs[i]], t.tail[hs[j]],
                  factor * tensor(g[i], g[j]), scale);
    }
  }
  report.negative_weights_before = count_edges(weights).negative_interior;
  return assemble_laplacian(t.vertex_count, weights, vertex_masses(t), std::move(report));
}

}  // namespace texgen::surfaces
