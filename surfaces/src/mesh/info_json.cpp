#include <nlohmann/json.hpp>

#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces {

namespace {
nlohmann::json optional_number(const std::optional<long>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}
nlohmann::json vec3(const glm::dvec3& v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}
}  // namespace

void to_json(nlohmann::json& j, const ComponentInfo& c) {
  j = nlohmann::json{{"vertices", c.vertices},
                     {"edges", c.edges},
                     {"faces", c.faces},
                     {"boundary_loops", c.boundary_loops},
                     {"euler_characteristic", c.euler_characteristic},
                     {"manifold", c.manifold},
                     {"orientable", c.orientable},
                     {"genus", optional_number(c.genus)}};
}

void to_json(nlohmann::json& j, const MeshInfo& info) {
  j = nlohmann::json{{"source", info.source},
                     {"format", info.format},
                     {"vertices", info.vertices},
                     {"unreferenced_vertices", info.unreferenced_vertices},
                     {"faces", info.faces},
                     {"triangles", info.triangles},
                     {"edges", info.edges},
                     {"components", info.components},
                     {"boundary_edges", info.boundary_edges},
                     {"boundary_loops", info.boundary_loops},
                     {"closed", info.closed()},
                     {"euler_characteristic", info.euler_characteristic},
                     {"genus", optional_number(info.genus)},
                     {"non_manifold_edges", info.non_manifold_edges},
                     {"non_manifold_vertices", info.non_manifold_vertices},
                     {"non_manifold_faces", info.non_manifold_faces},
                     {"inconsistently_oriented_edges", info.inconsistently_oriented_edges},
                     {"degenerate_faces", info.degenerate_faces},
                     {"duplicate_faces", info.duplicate_faces},
                     {"non_finite_vertices", info.non_finite_vertices},
                     {"bbox_min", vec3(info.bbox_min)},
                     {"bbox_max", vec3(info.bbox_max)},
                     {"bbox_diagonal", info.bbox_diagonal()},
                     {"has_uvs", info.has_uvs},
                     {"uv_seam_edges", info.uv_seam_edges},
                     {"component_details", info.component_details}};
}

}  // namespace texgen::surfaces
