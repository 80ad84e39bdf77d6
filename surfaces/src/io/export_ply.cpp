// Binary little-endian PLY writer with per-vertex sRGB colours and per-corner texcoords.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "io/export_common.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/io/export.hpp"

namespace texgen::surfaces {

namespace {

void append_u32_le(std::string& out, std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) {
    out += static_cast<char>((value >> shift) & 0xffu);
  }
}

void append_float_le(std::string& out, double value) {
  append_u32_le(out, std::bit_cast<std::uint32_t>(static_cast<float>(value)));
}

/// Linear [0,1] -> 8-bit sRGB (IEC 61966-2-1), rounded to nearest.
unsigned char srgb8(float linear) {
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);  // NaN -> 0 below
  const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  const double scaled = std::round(encoded * 255.0);
  return static_cast<unsigned char>(scaled >= 0.0 && scaled <= 255.0 ? scaled : 0.0);
}

std::string ply_bytes(const SurfaceMesh& surface, std::span<const glm::vec3> colors) {
  const TriMesh& mesh = surface.mesh;
  const detail::VertexOrder order = detail::live_vertices(mesh);
  std::size_t faces = 0;
  for ([[maybe_unused]] const auto fh : mesh.faces()) ++faces;
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment texgen textured mesh\n";
  out += "element vertex " + std::to_string(order.vertices.size()) + "\n";
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz"}) {
    out += std::string("property float ") + name + "\n";
  }
  if (!colors.empty()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(faces) + "\n";
  out += "property list uchar int vertex_indices\n";
  if (surface.has_uvs) out += "property list uchar float texcoord\n";
  out += "end_header\n";

  out.reserve(out.size() + 27 * order.vertices.size() + 38 * faces);
  for (const auto vh : order.vertices) {
    const auto& p = mesh.point(vh);
    for (int i = 0; i < 3; ++i) append_float_le(out, p[i]);
    const glm::dvec3 n = detail::unit_vertex_normal(mesh, vh);
    for (int i = 0; i < 3; ++i) append_float_le(out, n[i]);
    if (!colors.empty()) {
      const glm::vec3& c = colors[static_cast<std::size_t>(vh.idx())];
      for (int i = 0; i < 3; ++i) out += static_cast<char>(srgb8(c[i]));
    }
  }
  for (const auto fh : mesh.faces()) {
    out += static_cast<char>(3);
    for (const auto heh : mesh.fh_range(fh)) {
      const auto vh = mesh.to_vertex_handle(heh);
      append_u32_le(
          out, static_cast<std::uint32_t>(order.output_index[static_cast<std::size_t>(vh.idx())]));
    }
    if (surface.has_uvs) {
      out += static_cast<char>(6);
      for (const auto heh : mesh.fh_range(fh)) {
        const auto& t = mesh.texcoord2D(heh);
        append_float_le(out, t[0]);
        append_float_le(out, t[1]);
      }
    }
  }
  return out;
}

}  // namespace

void stage_ply(const SurfaceMesh& mesh, std::span<const glm::vec3> linear_colors,
               const std::string& stem, core::StagedFiles& staged) {
  detail::check_export_stem(stem);
  const std::string name = stem + ".ply";
  if (!linear_colors.empty() && linear_colors.size() != mesh.mesh.n_vertices()) {
    throw core::Error(
        staged.final_path(name).string(),
        "got " + std::to_string(linear_colors.size()) + " vertex colours for a mesh of " +
            std::to_string(mesh.mesh.n_vertices()) + " vertices: give one per vertex, or none");
  }
  detail::stage_bytes(staged, name, ply_bytes(mesh, linear_colors));
}

void write_ply(const SurfaceMesh& mesh, std::span<const glm::vec3> linear_colors,
               const std::filesystem::path& ply_path) {
  const detail::PathParts parts = detail::split_mesh_path(ply_path);
  core::StagedFiles staged(parts.folder);
  stage_ply(mesh, linear_colors, parts.stem, staged);
  staged.commit();
}

}  // namespace texgen::surfaces
