// glTF 2.0 (.gltf with external or embedded buffers, .glb) through tinygltf, after its
// buffer and image uris are checked to stay beside the file (gltf_uris.hpp). The default
// scene's node tree is walked with its transforms; every mesh instance contributes its
// triangle primitives (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; points and lines are
// skipped). glTF splits vertices at uv seams; within one instance, vertices at identical
// positions are merged so the seam becomes a uv discontinuity on one connected surface.

#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "io/gltf_accessors.hpp"
#include "io/gltf_nesting.hpp"
#include "io/gltf_uris.hpp"
#include "io/import_text.hpp"
#include "io/mesh_readers.hpp"
#include "mesh/vertex_weld.hpp"

namespace texgen::surfaces::detail {

namespace {

// Images are not needed for the surface; skipping them also avoids failing on a missing
// texture file.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                  const unsigned char*, int, void*) {
  return true;
}

std::string first_line(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  const auto end = text.find_first_of("\r\n", begin);
  return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

glm::dmat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) {
    m = glm::translate(m,
                       glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {  // x, y, z, w
    m *= glm::mat4_cast(
        glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  }
  if (node.scale.size() == 3) {
    m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return m;
}

class GltfAssembler {
 public:
  GltfAssembler(const std::filesystem::path& path, const tinygltf::Model& model)
      : path_(path), model_(model) {}

  RawMesh assemble() {
    if (model_.scenes.empty()) {
      for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
        add_instance(static_cast<int>(m), glm::dmat4(1.0));
      }
    } else {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (static_cast<std::size_t>(scene) >= model_.scenes.size()) {
        fail(path_, "the default scene " + std::to_string(scene) + " does not exist");
      }
      for (const int node : model_.scenes[static_cast<std::size_t>(scene)].nodes) {
        visit(node, glm::dmat4(1.0), 0);
      }
    }
    if (mesh_.face_count() == 0) {
      fail(path_, skipped_primitives_ > 0
                      ? "no faces: the scene's primitives are all points or lines"
                      : "no faces: the scene holds no meshes");
    }
    return std::move(mesh_);
  }

 private:
  void visit(int index, const glm::dmat4& parent, int depth) {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size()) {
      fail(path_, "the scene refers to node " + std::to_string(index) + ", which does not exist");
    }
    if (depth > 256) fail(path_, "the node hierarchy is deeper than 256 levels (a cycle?)");
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
    const glm::dmat4 world = parent * local_transform(node);
    if (node.mesh >= 0) add_instance(node.mesh, world);
    for (const int child : node.children) visit(child, world, depth + 1);
  }

  void add_instance(int mesh_index, const glm::dmat4& world) {
    if (static_cast<std::size_t>(mesh_index) >= model_.meshes.size()) {
      fail(path_, "a node refers to mesh " + std::to_string(mesh_index) + ", which does not exist");
    }
    // A mirroring transform turns the triangles inside out unless their order flips too.
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    std::vector<glm::dvec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::array<glm::dvec2, 3>> triangle_uvs;
    bool any_uvs = false;
    const auto& primitives = model_.meshes[static_cast<std::size_t>(mesh_index)].primitives;
    for (const tinygltf::Primitive& primitive : primitives) {
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES &&
          primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          primitive.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ++skipped_primitives_;
        continue;
      }
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) {
        fail(path_, "a triangle primitive of mesh " + std::to_string(mesh_index) +
                        " has no POSITION attribute");
      }
      const std::vector<double> xyz =
          read_accessor_values(path_, model_, position->second, 3, "POSITION");
      const std::size_t n = xyz.size() / 3;
      std::vector<double> uv;
      if (const auto t = primitive.attributes.find("TEXCOORD_0"); t != primitive.attributes.end()) {
        uv = read_accessor_values(path_, model_, t->second, 2, "TEXCOORD_0");
        if (uv.size() / 2 != n) fail(path_, "TEXCOORD_0 and POSITION counts differ");
        any_uvs = true;
      }
      std::vector<std::uint32_t> indices;
      if (primitive.indices >= 0) {
        indices = read_accessor_indices(path_, model_, primitive.indices);
      } else {
        indices.resize(n);
        for (std::uint32_t i = 0; i < n; ++i) indices[i] = i;
      }
      for (const std::uint32_t i : indices) {
        if (i >= n) {
          fail(path_, "an index (" + std::to_string(i) + ") reaches past the " + std::to_string(n) +
                          " vertices of its primitive");
        }
      }
      const auto base = static_cast<std::uint32_t>(positions.size());
      for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec4 p = world * glm::dvec4(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], 1.0);
        positions.emplace_back(p.x, p.y, p.z);
      }
      auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (mirrored) std::swap(b, c);
        triangles.push_back({base + a, base + b, base + c});
        std::array<glm::dvec2, 3> corner_uv{};
        if (!uv.empty()) {
          const std::array<std::uint32_t, 3> local{a, b, c};
          for (std::size_t k = 0; k < 3; ++k) {
            corner_uv[k] = {uv[2 * local[k]], 1.0 - uv[2 * local[k] + 1]};  // top-left origin
          }
        }
        triangle_uvs.push_back(corner_uv);
      };
      const std::size_t m = indices.size();
      if (primitive.mode == TINYGLTF_MODE_TRIANGLES) {
        for (std::size_t k = 0; k + 2 < m; k += 3) emit(indices[k], indices[k + 1], indices[k + 2]);
      } else if (primitive.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t k = 0; k + 2 < m; ++k) {
          if (k % 2 == 0) {
            emit(indices[k], indices[k + 1], indices[k + 2]);
          } else {
            emit(indices[k + 1], indices[k], indices[k + 2]);
          }
        }
      } else {
        for (std::size_t k = 1; k + 1 < m; ++k) emit(indices[0], indices[k], indices[k + 1]);
      }
    }
    append_welded(positions, triangles, any_uvs ? &triangle_uvs : nullptr);
  }

  void append_welded(const std::vector<glm::dvec3>& positions,
                     const std::vector<std::array<std::uint32_t, 3>>& triangles,
                     const std::vector<std::array<glm::dvec2, 3>>* uvs) {
    const std::vector<std::uint32_t> merged = weld_map(positions, 0.0);
    std::vector<std::uint32_t> new_index(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      new_index[i] = merged[i] == i ? mesh_.add_vertex(positions[i]) : new_index[merged[i]];
    }
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const std::array<std::uint32_t, 3> v{new_index[triangles[t][0]], new_index[triangles[t][1]],
                                           new_index[triangles[t][2]]};
      if (uvs != nullptr) {
        mesh_.add_face(v, (*uvs)[t]);
      } else {
        mesh_.add_face(v);
      }
    }
  }

  const std::filesystem::path& path_;
  const tinygltf::Model& model_;
  RawMesh mesh_;
  std::size_t skipped_primitives_ = 0;
};

}  // namespace

RawMesh read_gltf(const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&ignore_image, nullptr);
  tinygltf::Model model;
  std::string error;
  std::string warning;
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool binary = extension == ".glb";
  // Read once here, so the uris are checked before tinygltf opens any file they name.
  const std::string bytes = read_file_bytes(path);
  check_gltf_uris(path, bytes, binary);
  check_gltf_nesting(path, bytes, binary);
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    fail(path, "the file is larger than tinygltf reads (4 GiB)");
  }
  const auto size = static_cast<unsigned int>(bytes.size());
  const std::string folder = path.parent_path().string();
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           size, folder)
             : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), size, folder);
  if (!ok) {
    const std::string why = first_line(error);
    fail(path, why.empty() ? "tinygltf could not parse the file" : "invalid glTF: " + why);
  }
  RawMesh mesh = GltfAssembler(path, model).assemble();
  mesh.source = path.string();
  mesh.format = binary ? "glb" : "gltf";
  return mesh;
}

}  // namespace texgen::surfaces::detail
