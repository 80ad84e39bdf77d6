#include <nlohmann/json.hpp>

#include "texgen/surfaces/laplacian/laplacian.hpp"

namespace texgen::surfaces {

void to_json(nlohmann::json& j, const LaplacianReport& r) {
  j = nlohmann::json{{"method", r.method},
                     {"vertices", r.vertices},
                     {"isolated_vertices", r.isolated_vertices},
                     {"faces", r.faces},
                     {"degenerate_faces", r.degenerate_faces},
                     {"edges", r.edges},
                     {"boundary_edges", r.boundary_edges},
                     {"negative_weights_before", r.negative_weights_before},
                     {"flips", r.flips},
                     {"negative_weights_after", r.negative_weights_after},
                     {"negative_boundary_weights", r.negative_boundary_weights},
                     {"min_weight_after", r.min_weight_after},
                     {"flip_cap_reached", r.flip_cap_reached}};
}

}  // namespace texgen::surfaces
