#include "texgen/surfaces/io/import.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <system_error>

#include "io/import_text.hpp"
#include "io/mesh_readers.hpp"

namespace texgen::surfaces {

namespace {

constexpr std::array<std::string_view, 6> kExtensions = {".obj", ".off",  ".ply",
                                                         ".stl", ".gltf", ".glb"};

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string extension_list() {
  std::string out;
  for (const auto ext : kExtensions) out += (out.empty() ? "" : ", ") + std::string(ext);
  return out;
}

void check_readable(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) detail::fail(path, "no such file");
  if (std::filesystem::is_directory(status)) {
    detail::fail(path, "is a directory, not a mesh file");
  }
}

}  // namespace

std::span<const std::string_view> supported_mesh_extensions() {
  return kExtensions;
}

RawMesh read_raw_mesh(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  RawMesh (*reader)(const std::filesystem::path&) = nullptr;
  if (ext == ".obj") reader = &detail::read_obj;
  if (ext == ".off") reader = &detail::read_off;
  if (ext == ".ply") reader = &detail::read_ply;
  if (ext == ".stl") reader = &detail::read_stl;
  if (ext == ".gltf" || ext == ".glb") reader = &detail::read_gltf;
  if (reader == nullptr) {
    detail::fail(path, (ext.empty() ? std::string("no file extension")
                                    : "unknown mesh format '" + ext + "'") +
                           " (supported: " + extension_list() + ")");
  }
  check_readable(path);
  RawMesh mesh = reader(path);
  if (mesh.face_count() == 0) {
    detail::fail(path, "no faces (" + std::to_string(mesh.positions.size()) +
                           " vertices): an empty mesh or a point cloud cannot be textured");
  }
  return mesh;
}

SurfaceMesh import_mesh(const std::filesystem::path& path) {
  const RawMesh raw = read_raw_mesh(path);
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    const glm::dvec3& p = raw.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      detail::fail(path, "vertex " + std::to_string(i) + " (0-based) has a " +
                             (std::isnan(p.x + p.y + p.z) ? "NaN" : "infinite") +
                             " coordinate; fix or remove it before texturing");
    }
  }
  return build_surface_mesh(raw);
}

}  // namespace texgen::surfaces
