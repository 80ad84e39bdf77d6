#pragma once
// Reading glTF accessors with every offset checked against its buffer (tinygltf does not
// check them all), as doubles or as indices.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace texgen::surfaces::detail {

/// Accessor `index` as `count * components` doubles (normalized integers mapped to [0, 1]
/// or [-1, 1]). Fails with core::Error(path, ...) naming `what` when the accessor is
/// missing, sparse, of another element size or reaches outside its buffer.
std::vector<double> read_accessor_values(const std::filesystem::path& path,
                                         const tinygltf::Model& model, int index, int components,
                                         const std::string& what);

/// Index accessor `index` (unsigned byte, short or int scalars).
std::vector<std::uint32_t> read_accessor_indices(const std::filesystem::path& path,
                                                 const tinygltf::Model& model, int index);

}  // namespace texgen::surfaces::detail
