#include "io/export_common.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/core/text_file.hpp"

namespace texgen::surfaces::detail {

namespace {

template <typename T>
void append_shortest(std::string& out, T value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

bool finite_in(const glm::vec3& v, float lo, float hi) {
  for (int i = 0; i < 3; ++i) {
    if (!(v[i] >= lo && v[i] <= hi)) return false;
  }
  return true;
}

}  // namespace

void append_number(std::string& out, double value) {
  append_shortest(out, value);
}
void append_number(std::string& out, float value) {
  append_shortest(out, value);
}

void check_export_stem(const std::string& stem) {
  if (stem.empty() || stem == "." || stem == ".." ||
      stem.find_first_of("/\\") != std::string::npos) {
    throw core::Error("mesh file name '" + stem + "'",
                      "give a plain, non-empty file name without '/' or '\\'");
  }
}

bool references_maps(const MaterialFiles& material) {
  return !material.basecolor.empty() || !material.height.empty() || !material.normal.empty() ||
         !material.displacement.empty();
}

void check_material(const MaterialFiles& material, const SurfaceMesh& mesh,
                    const std::string& file) {
  if (material.name.empty() || material.name.find_first_of(" \t\r\n") != std::string::npos) {
    throw core::Error(file, "material name '" + material.name +
                                "' must be non-empty and without spaces or line breaks");
  }
  for (const std::string* map :
       {&material.basecolor, &material.height, &material.normal, &material.displacement}) {
    if (map->find_first_of("\r\n") != std::string::npos) {
      throw core::Error(file, "map file name '" + *map + "' holds a line break");
    }
  }
  if (!(std::isfinite(material.bump_scale) && material.bump_scale > 0.0f)) {
    throw core::Error(file,
                      "bump scale must be a finite number > 0 (object units for height "
                      "0..1, i.e. 2 * amplitude)");
  }
  if (!finite_in(material.ka, 0.0f, 1.0f) || !finite_in(material.kd, 0.0f, 1.0f) ||
      !finite_in(material.ks, 0.0f, 1.0f)) {
    throw core::Error(file, "ka, kd and ks must each lie in [0, 1]");
  }
  if (!(material.ns >= 0.0f && material.ns <= 10000.0f)) {
    throw core::Error(file, "Phong exponent ns must lie in [0, 10000]");
  }
  if (references_maps(material) && !mesh.has_uvs) {
    throw core::Error(file,
                      "the material refers to texture maps but the mesh has no uvs: "
                      "give the mesh a uv atlas first, or export without maps");
  }
}

VertexOrder live_vertices(const TriMesh& mesh) {
  VertexOrder order;
  order.output_index.assign(mesh.n_vertices(), -1);
  order.vertices.reserve(mesh.n_vertices());
  for (const auto vh : mesh.vertices()) {  // skips deleted vertices
    order.output_index[static_cast<std::size_t>(vh.idx())] =
        static_cast<std::int64_t>(order.vertices.size());
    order.vertices.push_back(vh);
  }
  return order;
}

glm::dvec3 unit_vertex_normal(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  const auto& n = mesh.normal(vh);
  const glm::dvec3 v(n[0], n[1], n[2]);
  const double length = glm::length(v);
  if (!(length > 0.0) || !std::isfinite(length)) return {0.0, 0.0, 1.0};
  return v / length;
}

void stage_bytes(core::StagedFiles& staged, const std::string& file_name,
                 const std::string& bytes) {
  const std::filesystem::path final_path = staged.final_path(file_name);
  core::detail::write_text_file(bytes, staged.stage(file_name), final_path);
}

PathParts split_mesh_path(const std::filesystem::path& path) {
  PathParts parts;
  parts.folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  parts.stem = path.stem().string();
  std::error_code error;
  if (!std::filesystem::is_directory(parts.folder, error)) {
    throw core::Error(path.string(), "folder '" + parts.folder.string() + "' does not exist");
  }
  return parts;
}

}  // namespace texgen::surfaces::detail
