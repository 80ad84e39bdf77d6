// Areas and edge lengths of a mesh, and the report's JSON.

#include <nlohmann/json.hpp>

#include "remesh/operations.hpp"
#include "texgen/surfaces/remesh/remesh.hpp"

namespace texgen::surfaces {

namespace remesh_detail {

double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (const auto fh : mesh.faces()) {
    TriMesh::Point p[3];
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) {
      if (k < 3) p[k] = mesh.point(vh);
      ++k;
    }
    area += 0.5 * OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
  }
  return area;
}

double mean_edge_length(const TriMesh& mesh) {
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto eh : mesh.edges()) {
    sum += mesh.calc_edge_length(eh);
    ++count;
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace remesh_detail

nlohmann::json RemeshReport::to_json() const {
  return nlohmann::json{{"input_vertices", input_vertices},
                        {"input_faces", input_faces},
                        {"estimated_vertices", estimated_vertices},
                        {"decimated_vertices", decimated_vertices},
                        {"output_vertices", output_vertices},
                        {"output_faces", output_faces},
                        {"target_edge", target_edge},
                        {"mean_edge", mean_edge},
                        {"min_edge", min_edge},
                        {"max_edge", max_edge},
                        {"fraction_within", fraction_within},
                        {"iterations", iterations},
                        {"seconds", seconds}};
}

}  // namespace texgen::surfaces
