// glTF 2.0 writer: a tinygltf::Model serialised by tinygltf, with the buffer moved out of
// the JSON into <stem>.bin and images referred to by uri (never embedded).

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "io/export_common.hpp"
#include "io/export_gltf_vertices.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/io/export.hpp"

namespace texgen::surfaces {

namespace {

constexpr int kArrayBuffer = 34962;         // TINYGLTF_TARGET_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER

/// RFC 3986 percent-encoding of everything but unreserved characters.
std::string uri_encode(const std::string& name) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) != 0 || c == '-' || c == '.' || c == '_' || c == '~') {
      out += c;
    } else {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15u];
    }
  }
  return out;
}

// Never let tinygltf write or embed image files: images stay external, by uri.
bool keep_image_uri(const std::string*, const std::string*, const tinygltf::Image*, bool,
                    std::string*, void*) {
  return false;
}

class ModelBuilder {
 public:
  ModelBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "texgen";
    model_.buffers.emplace_back();
  }

  /// Appends `values` as a buffer view + accessor; returns the accessor index.
  template <typename T>
  int add_accessor(const std::vector<T>& values, int component_type, int type, int components,
                   int target, bool with_bounds) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();  // every element is 4 bytes, so offsets stay aligned
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size() - 1);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = values.size() / static_cast<std::size_t>(components);
    if (with_bounds) {
      accessor.minValues.assign(static_cast<std::size_t>(components),
                                std::numeric_limits<double>::infinity());
      accessor.maxValues.assign(static_cast<std::size_t>(components),
                                -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  /// Adds image + texture for `file`; returns the texture index.
  int add_texture(const std::string& file, int sampler) {
    tinygltf::Image image;
    image.uri = uri_encode(file);
    model_.images.push_back(image);
    tinygltf::Texture texture;
    texture.source = static_cast<int>(model_.images.size() - 1);
    texture.sampler = sampler;
    model_.textures.push_back(texture);
    return static_cast<int>(model_.textures.size() - 1);
  }

  tinygltf::Model& model() { return model_; }

 private:
  tinygltf::Model model_;
};

tinygltf::Material make_material(const MaterialFiles& material, ModelBuilder& builder) {
  tinygltf::Material out;
  out.name = material.name;
  out.pbrMetallicRoughness.baseColorFactor = {material.kd.r, material.kd.g, material.kd.b, 1.0};
  out.pbrMetallicRoughness.metallicFactor = 0.0;
  // Blinn-Phong exponent -> microfacet alpha = sqrt(2 / (ns + 2)); glTF roughness = sqrt(alpha).
  out.pbrMetallicRoughness.roughnessFactor =
      std::pow(2.0 / (static_cast<double>(material.ns) + 2.0), 0.25);
  out.doubleSided = false;
  if (material.basecolor.empty() && material.normal.empty()) return out;

  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  const int wrap =
      material.repeat ? TINYGLTF_TEXTURE_WRAP_REPEAT : TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  sampler.wrapS = wrap;
  sampler.wrapT = wrap;
  builder.model().samplers.push_back(sampler);
  const int sampler_index = static_cast<int>(builder.model().samplers.size() - 1);
  if (!material.basecolor.empty()) {
    out.pbrMetallicRoughness.baseColorTexture.index =
        builder.add_texture(material.basecolor, sampler_index);
    out.pbrMetallicRoughness.baseColorTexture.texCoord = 0;
  }
  if (!material.normal.empty()) {
    out.normalTexture.index = builder.add_texture(material.normal, sampler_index);
    out.normalTexture.texCoord = 0;
    out.normalTexture.scale = 1.0;
  }
  return out;
}

/// The .gltf JSON text (buffer 0 referring to `bin_name`) and the .bin bytes.
struct GltfFiles {
  std::string json;
  std::string bin;
};

GltfFiles build_gltf(const SurfaceMesh& surface, const MaterialFiles& material,
                     const std::string& bin_name, const std::string& gltf_path) {
  const detail::GltfVertexArrays arrays = detail::split_for_gltf(surface);
  ModelBuilder builder;
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = builder.add_accessor(
      arrays.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer, true);
  primitive.attributes["NORMAL"] = builder.add_accessor(
      arrays.normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer, false);
  if (surface.has_uvs) {
    primitive.attributes["TEXCOORD_0"] = builder.add_accessor(
        arrays.uvs, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, 2, kArrayBuffer, false);
    primitive.attributes["TANGENT"] = builder.add_accessor(
        arrays.tangents, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4, kArrayBuffer, false);
  }
  primitive.indices = builder.add_accessor(arrays.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                           TINYGLTF_TYPE_SCALAR, 1, kElementArrayBuffer, false);
  tinygltf::Model& model = builder.model();
  model.materials.push_back(make_material(material, builder));
  primitive.material = 0;

  tinygltf::Mesh mesh;
  mesh.name =
      surface.source.empty() ? "mesh" : std::filesystem::path(surface.source).stem().string();
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = mesh.name;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  GltfFiles files;
  const std::vector<unsigned char>& data = model.buffers[0].data;
  files.bin.assign(data.begin(), data.end());
  // tinygltf's stream writer embeds buffers as data URIs; keep the JSON small and the data
  // in the .bin instead (its length and views stay as serialised).
  model.buffers[0].data.clear();
  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(&keep_image_uri, nullptr);
  std::ostringstream stream;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, false)) {
    throw core::Error(gltf_path, "tinygltf could not serialise the model");
  }
  nlohmann::json json = nlohmann::json::parse(stream.str());
  json["buffers"][0] = {{"byteLength", files.bin.size()}, {"uri", uri_encode(bin_name)}};
  files.json = json.dump(1, '\t') + "\n";
  return files;
}

}  // namespace

void stage_gltf(const SurfaceMesh& mesh, const MaterialFiles& material, const std::string& stem,
                core::StagedFiles& staged) {
  detail::check_export_stem(stem);
  const std::string gltf_name = stem + ".gltf";
  const std::string bin_name = stem + ".bin";
  const std::string gltf_path = staged.final_path(gltf_name).string();
  detail::check_material(material, mesh, gltf_path);
  if (mesh.mesh.faces().begin() == mesh.mesh.faces().end()) {  // no live face
    throw core::Error(gltf_path, "the mesh has no faces: glTF needs at least one triangle");
  }
  const GltfFiles files = build_gltf(mesh, material, bin_name, gltf_path);
  detail::stage_bytes(staged, gltf_name, files.json);
  detail::stage_bytes(staged, bin_name, files.bin);
}

void write_gltf(const SurfaceMesh& mesh, const MaterialFiles& material,
                const std::filesystem::path& gltf_path) {
  const detail::PathParts parts = detail::split_mesh_path(gltf_path);
  core::StagedFiles staged(parts.folder);
  stage_gltf(mesh, material, parts.stem, staged);
  staged.commit();
}

}  // namespace texgen::surfaces
