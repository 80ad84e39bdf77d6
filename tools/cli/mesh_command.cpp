// `texgen mesh`: meshes in, textured meshes out. `texgen mesh [FILE] --texture solid:NAME
// -o DIR` writes the mesh (OBJ + MTL, glTF or PLY) with its texture set; `texgen mesh info
// FILE` prints a mesh's counts, topology and defects, as aligned text or `--json`.

#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "global_options.hpp"
#include "mesh_texture_command.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::cli {

namespace {

struct MeshInfoRequest {
  std::string file;
  bool json = false;
};

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

std::string point(const glm::dvec3& p) {
  return "(" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) + ")";
}

// "1 loop", "2 loops".
std::string count(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string genus_text(const std::optional<long>& genus) {
  return genus ? std::to_string(*genus) : "undefined (non-manifold or non-orientable part)";
}

using Rows = std::vector<std::pair<std::string, std::string>>;

Rows describe(const surfaces::MeshInfo& info) {
  Rows rows;
  const auto add = [&rows](std::string label, std::string value) {
    rows.emplace_back(std::move(label), std::move(value));
  };
  add("file", info.source);
  add("format", info.format);
  add("vertices", std::to_string(info.vertices) +
                      (info.unreferenced_vertices > 0
                           ? " (" + std::to_string(info.unreferenced_vertices) + " unused)"
                           : ""));
  add("faces", std::to_string(info.faces) + " (" + std::to_string(info.triangles) + " triangles)");
  add("edges", std::to_string(info.edges));
  add("components", std::to_string(info.components));
  add("boundary", info.closed() ? "closed"
                                : count(info.boundary_loops, "loop") + ", " +
                                      count(info.boundary_edges, "edge"));
  add("euler characteristic", std::to_string(info.euler_characteristic));
  add("genus", genus_text(info.genus));
  add("uvs", info.has_uvs ? "yes, " + count(info.uv_seam_edges, "seam edge") : "no");
  add("bounding box", point(info.bbox_min) + " to " + point(info.bbox_max) + ", diagonal " +
                          number(info.bbox_diagonal()));
  add("non-manifold edges", std::to_string(info.non_manifold_edges));
  add("non-manifold vertices", std::to_string(info.non_manifold_vertices));
  add("non-manifold faces",
      std::to_string(info.non_manifold_faces) +
          (info.non_manifold_faces > 0 ? " (refused by OpenMesh, split off)" : ""));
  add("flipped-face edges", std::to_string(info.inconsistently_oriented_edges));
  add("degenerate faces", std::to_string(info.degenerate_faces));
  add("duplicate faces", std::to_string(info.duplicate_faces));
  add("non-finite vertices", std::to_string(info.non_finite_vertices));
  if (info.components > 1) {
    constexpr std::size_t kListed = 10;
    for (std::size_t i = 0; i < info.component_details.size() && i < kListed; ++i) {
      const surfaces::ComponentInfo& c = info.component_details[i];
      add("component " + std::to_string(i + 1),
          std::to_string(c.vertices) + " vertices, " + count(c.faces, "face") + ", " +
              count(c.boundary_loops, "boundary loop") + ", genus " +
              (c.genus ? std::to_string(*c.genus) : "undefined"));
    }
    if (info.components > kListed) {
      add("", "... " + std::to_string(info.components - kListed) + " more (see --json)");
    }
  }
  return rows;
}

void print_rows(const Rows& rows) {
  std::size_t width = 0;
  for (const auto& [label, value] : rows) width = std::max(width, label.size());
  for (const auto& [label, value] : rows) {
    std::cout << std::left << std::setw(static_cast<int>(width + 2)) << label << value << '\n';
  }
}

void run_info(const MeshInfoRequest& request) {
  const surfaces::MeshInfo info = surfaces::inspect(surfaces::read_raw_mesh(request.file));
  if (request.json) {
    std::cout << nlohmann::json(info).dump(2) << '\n';
  } else {
    print_rows(describe(info));
  }
}

}  // namespace

void register_mesh(CLI::App& app, const GlobalOptions& global) {
  auto* mesh = app.add_subcommand(
      "mesh",
      "Texture a mesh: repair, UV atlas, bake a texture set, displace, export (OBJ+MTL, glTF, "
      "PLY); or inspect one with `texgen mesh info FILE`");
  mesh->require_subcommand(0, 1);
  register_mesh_texture(*mesh, global);

  auto request = std::make_shared<MeshInfoRequest>();
  auto* info = mesh->add_subcommand(
      "info", "Print a mesh's counts, topology (components, boundary loops, genus) and defects");
  info->add_option("file", request->file, "Mesh file (.obj .off .ply .stl .gltf .glb)")->required();
  info->add_flag("--json", request->json, "Print JSON instead of aligned text");
  info->callback([request] { run_info(*request); });
}

}  // namespace texgen::cli
