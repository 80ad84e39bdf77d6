// Wavefront OBJ + MTL writer.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "io/export_common.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/io/export.hpp"

namespace texgen::surfaces {

namespace {

constexpr std::array<std::pair<MtlFlavour, const char*>, 2> kMtlFlavourNames{
    {{MtlFlavour::blender, "blender"}, {MtlFlavour::spec, "spec"}}};

void append_vec3(std::string& out, const char* keyword, const glm::dvec3& v) {
  out += keyword;
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    detail::append_number(out, v[i]);
  }
  out += '\n';
}

void append_color(std::string& out, const char* keyword, const glm::vec3& c) {
  out += keyword;
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    detail::append_number(out, c[i]);
  }
  out += '\n';
}

void append_bump(std::string& out, float bump_multiplier, const std::string& map) {
  out += "map_Bump -bm ";
  detail::append_number(out, bump_multiplier);
  out += " " + map + "\n";
}

std::string mtl_text(const MaterialFiles& material, MtlFlavour flavour) {
  std::string out = "# texgen material (" + std::string(mtl_flavour_name(flavour)) +
                    " flavour)\nnewmtl " + material.name + "\n";
  append_color(out, "Ka", material.ka);
  append_color(out, "Kd", material.kd);
  append_color(out, "Ks", material.ks);
  out += "Ns ";
  detail::append_number(out, material.ns);
  out += "\nillum 2\n";
  if (!material.basecolor.empty()) out += "map_Kd " + material.basecolor + "\n";
  switch (flavour) {
    case MtlFlavour::blender:
      // The normal map where Blender looks for it, at the Normal Map node's full strength.
      if (!material.normal.empty()) append_bump(out, 1.0f, material.normal);
      if (!material.displacement.empty()) out += "disp " + material.displacement + "\n";
      break;
    case MtlFlavour::spec:
      if (!material.height.empty()) append_bump(out, material.bump_scale, material.height);
      if (!material.displacement.empty()) out += "disp " + material.displacement + "\n";
      if (!material.normal.empty()) out += "norm " + material.normal + "\n";
      break;
  }
  return out;
}

std::string obj_text(const SurfaceMesh& surface, const MaterialFiles& material,
                     const std::string& mtl_name) {
  const TriMesh& mesh = surface.mesh;
  const detail::VertexOrder order = detail::live_vertices(mesh);
  std::string out = "# texgen textured mesh\nmtllib " + mtl_name + "\n";
  out.reserve(out.size() + 160 * order.vertices.size());
  for (const auto vh : order.vertices) {
    const auto& p = mesh.point(vh);
    append_vec3(out, "v", glm::dvec3(p[0], p[1], p[2]));
  }
  // One vt per distinct uv, in order of first use: corners with equal uvs share it.
  std::map<std::pair<double, double>, std::uint64_t> texcoord_index;
  std::string texcoords;
  std::string faces;
  faces.reserve(48 * mesh.n_faces());
  for (const auto fh : mesh.faces()) {
    faces += 'f';
    for (const auto heh : mesh.fh_range(fh)) {
      const auto vh = mesh.to_vertex_handle(heh);
      const std::string vertex =
          std::to_string(order.output_index[static_cast<std::size_t>(vh.idx())] + 1);
      faces += ' ';
      faces += vertex;
      faces += '/';
      if (surface.has_uvs) {
        const auto& t = mesh.texcoord2D(heh);
        const auto [it, added] =
            texcoord_index.try_emplace({t[0], t[1]}, texcoord_index.size() + 1);
        if (added) {
          texcoords += "vt ";
          detail::append_number(texcoords, t[0]);
          texcoords += ' ';
          detail::append_number(texcoords, t[1]);
          texcoords += '\n';
        }
        faces += std::to_string(it->second);
      }
      faces += '/';
      faces += vertex;
    }
    faces += '\n';
  }
  out += texcoords;
  for (const auto vh : order.vertices) append_vec3(out, "vn", detail::unit_vertex_normal(mesh, vh));
  out += "usemtl " + material.name + "\n";
  out += faces;
  return out;
}

}  // namespace

MtlFlavour parse_mtl_flavour(const std::string& name) {
  for (const auto& [flavour, flavour_name] : kMtlFlavourNames) {
    if (name == flavour_name) return flavour;
  }
  throw core::Error("MTL flavour '" + name + "'", "unknown; valid flavours: blender, spec");
}

const char* mtl_flavour_name(MtlFlavour flavour) {
  for (const auto& [known, name] : kMtlFlavourNames) {
    if (known == flavour) return name;
  }
  return "";
}

MaterialFiles material_for_texture_set(const std::string& set_name, float height_amplitude) {
  MaterialFiles material;
  material.name = set_name;  // MTL names end at whitespace
  for (char& c : material.name) {
    if (c == ' ' || c == '\t') c = '_';
  }
  material.basecolor = set_name + "_basecolor.png";
  material.height = set_name + "_height.png";
  material.normal = set_name + "_normal.png";
  material.displacement = set_name + "_displacement.exr";
  material.bump_scale = 2.0f * height_amplitude;
  return material;
}

void stage_obj(const SurfaceMesh& mesh, const MaterialFiles& material, const std::string& stem,
               core::StagedFiles& staged, MtlFlavour flavour) {
  detail::check_export_stem(stem);
  const std::string obj_name = stem + ".obj";
  const std::string mtl_name = stem + ".mtl";
  detail::check_material(material, mesh, staged.final_path(obj_name).string());
  detail::stage_bytes(staged, obj_name, obj_text(mesh, material, mtl_name));
  detail::stage_bytes(staged, mtl_name, mtl_text(material, flavour));
}

void write_obj(const SurfaceMesh& mesh, const MaterialFiles& material,
               const std::filesystem::path& obj_path, MtlFlavour flavour) {
  const detail::PathParts parts = detail::split_mesh_path(obj_path);
  core::StagedFiles staged(parts.folder);
  stage_obj(mesh, material, parts.stem, staged, flavour);
  staged.commit();
}

}  // namespace texgen::surfaces
