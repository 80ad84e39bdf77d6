#include "io/gltf_accessors.hpp"

#include <algorithm>
#include <cstring>

#include <tiny_gltf.h>

#include "io/import_text.hpp"

namespace texgen::surfaces::detail {

namespace {

struct ElementRange {
  const unsigned char* first = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;
};

ElementRange locate(const std::filesystem::path& path, const tinygltf::Model& model, int index,
                    const std::string& what) {
  const std::string name = what + " accessor " + std::to_string(index);
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    fail(path, what + " refers to accessor " + std::to_string(index) + ", which does not exist");
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (accessor.sparse.isSparse) fail(path, name + " is sparse, which is not supported");
  if (accessor.bufferView < 0 ||
      static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size()) {
    fail(path, name + " has no valid bufferView");
  }
  const tinygltf::BufferView& view =
      model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    fail(path, name + ": its bufferView has no valid buffer");
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
  const int component_size =
      tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
  const int components =
      tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
  const int stride = accessor.ByteStride(view);
  if (component_size <= 0 || components <= 0 || stride <= 0) {
    fail(path, name + " has an invalid component type, element type or byte stride");
  }
  const std::size_t element = static_cast<std::size_t>(component_size) * components;
  const std::size_t view_end = view.byteOffset + view.byteLength;
  const std::size_t start = view.byteOffset + accessor.byteOffset;
  if (view_end > buffer.data.size() || view_end < view.byteOffset) {
    fail(path, name + ": its bufferView reaches past the end of its " +
                   std::to_string(buffer.data.size()) + "-byte buffer");
  }
  if (accessor.count > 0) {
    const std::size_t need = (accessor.count - 1) * static_cast<std::size_t>(stride) + element;
    if (accessor.count > buffer.data.size() || start > view_end || need > view_end - start) {
      fail(path, name + " reads " + std::to_string(accessor.count) +
                     " elements past the end of its bufferView (truncated buffer?)");
    }
  }
  ElementRange range;
  range.first = buffer.data.data() + start;
  range.stride = static_cast<std::size_t>(stride);
  range.count = accessor.count;
  range.component_type = accessor.componentType;
  range.components = components;
  range.normalized = accessor.normalized;
  return range;
}

template <typename T>
T load(const unsigned char* p) {
  T value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return static_cast<double>(load<float>(p));
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return load<double>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? load<std::uint8_t>(p) / 255.0 : load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return normalized ? load<std::uint16_t>(p) / 65535.0 : load<std::uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return normalized ? std::max(load<std::int8_t>(p) / 127.0, -1.0) : load<std::int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return normalized ? std::max(load<std::int16_t>(p) / 32767.0, -1.0) : load<std::int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return static_cast<double>(load<std::uint32_t>(p));
    case TINYGLTF_COMPONENT_TYPE_INT:
      return static_cast<double>(load<std::int32_t>(p));
    default:
      return 0.0;
  }
}

}  // namespace

std::vector<double> read_accessor_values(const std::filesystem::path& path,
                                         const tinygltf::Model& model, int index, int components,
                                         const std::string& what) {
  const ElementRange range = locate(path, model, index, what);
  if (range.components != components) {
    fail(path, what + " accessor " + std::to_string(index) + " has " +
                   std::to_string(range.components) + " components per element, expected " +
                   std::to_string(components));
  }
  const int size =
      tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(range.component_type));
  std::vector<double> out;
  out.reserve(range.count * static_cast<std::size_t>(components));
  for (std::size_t i = 0; i < range.count; ++i) {
    const unsigned char* element = range.first + i * range.stride;
    for (int c = 0; c < components; ++c) {
      out.push_back(component(element + c * size, range.component_type, range.normalized));
    }
  }
  return out;
}

std::vector<std::uint32_t> read_accessor_indices(const std::filesystem::path& path,
                                                 const tinygltf::Model& model, int index) {
  const ElementRange range = locate(path, model, index, "indices");
  const int type = range.component_type;
  if (range.components != 1 || (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    fail(path, "indices accessor " + std::to_string(index) +
                   " must hold unsigned byte, short or int scalars");
  }
  std::vector<std::uint32_t> out;
  out.reserve(range.count);
  for (std::size_t i = 0; i < range.count; ++i) {
    const unsigned char* p = range.first + i * range.stride;
    out.push_back(type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? load<std::uint8_t>(p)
                  : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? load<std::uint16_t>(p)
                                                                   : load<std::uint32_t>(p));
  }
  return out;
}

}  // namespace texgen::surfaces::detail
