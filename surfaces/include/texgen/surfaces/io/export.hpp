#pragma once
/// \file
/// Writing textured meshes: Wavefront OBJ + MTL, glTF 2.0 (.gltf + .bin, images by uri) and
/// binary PLY with per-vertex colours. Each format has a stage_* function that writes its
/// files as temporaries of a core::StagedFiles, so a caller can commit the mesh together with
/// its texture set (core::stage_texture_set) in one StagedFiles::commit(), and a write_*
/// convenience that stages and commits alone. Numbers are written so that they read back
/// exactly: OBJ text holds the shortest decimal of every double; glTF and PLY hold floats.
/// Failures are core::Error naming the file and the reason.

#include <filesystem>
#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "texgen/core/staged_files.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// The material a textured mesh refers to: the texture set's files (names relative to the
/// mesh file, i.e. in the same folder; empty = that map is not referenced) and Phong
/// coefficients (see shared/design.md's Phong model).
struct MaterialFiles {
  std::string name = "material";  ///< material name (MTL newmtl, glTF material name)
  std::string basecolor;          ///< e.g. "<set>_basecolor.png" (8-bit sRGB)
  std::string height;             ///< e.g. "<set>_height.png" (16-bit, mid-level 0.5)
  std::string normal;             ///< e.g. "<set>_normal.png" (tangent space, OpenGL)
  std::string displacement;       ///< e.g. "<set>_displacement.exr" (object units)
  /// Object units spanned by height-map values 0..1, i.e. 2 * the set's height amplitude;
  /// written as `map_Bump -bm` with MtlFlavour::spec. > 0 and finite; default 1.
  float bump_scale = 1.0f;
  glm::vec3 ka{0.1f};   ///< ambient reflectance, linear, each in [0,1]; default 0.1
  glm::vec3 kd{1.0f};   ///< diffuse reflectance (multiplies the colour map); default 1
  glm::vec3 ks{0.2f};   ///< specular reflectance; default 0.2
  float ns = 32.0f;     ///< Phong exponent, [0, 10000]; glTF roughness = (2 / (ns + 2))^(1/4)
  bool repeat = false;  ///< glTF sampler wraps (tileable set) instead of clamping (atlas)
};

/// Which MTL keys name the normal, height and displacement maps. OBJ readers disagree on
/// `map_Bump`: the MTL spec (and three.js' MTLLoader, Assimp) read it as a height (bump) map
/// with `norm` the normal map and `disp` the displacement; Blender's OBJ importers (the 3.x
/// C++ one and the legacy Python one) read `map_Bump`/`bump` as a tangent-space normal map,
/// its `-bm` as the Normal Map node's strength, and ignore `norm` and `disp`.
enum class MtlFlavour {
  blender,  ///< `map_Bump -bm 1 <normal>`, `disp <displacement>`; the height map is not named
  spec,     ///< `map_Bump -bm <bump_scale> <height>`, `disp <displacement>`, `norm <normal>`
};

/// "blender" or "spec" -> the flavour; throws core::Error listing the valid ones.
MtlFlavour parse_mtl_flavour(const std::string& name);
const char* mtl_flavour_name(MtlFlavour flavour);  ///< "blender", "spec"

/// The material of texture set `set_name` written by core::write_texture_set into the mesh's
/// folder: all four maps, bump_scale = 2 * `height_amplitude` (object units, > 0).
MaterialFiles material_for_texture_set(const std::string& set_name, float height_amplitude);

/// Stages `<stem>.obj` and `<stem>.mtl`: v, vt, vn (the mesh's vertex normals), triangles
/// `f v/vt/vn` (vt shared by corners with equal uvs, so seams stay), mtllib + usemtl; the
/// MTL holds Ka Kd Ks Ns, illum 2, map_Kd and, for the maps named in `material`, the keys
/// `flavour` gives them (see MtlFlavour). Without uvs, no vt is written. `stem` is a plain
/// file name without extension. Throws core::Error when the material names maps but the mesh
/// has no uvs, or a value is out of range.
void stage_obj(const SurfaceMesh& mesh, const MaterialFiles& material, const std::string& stem,
               core::StagedFiles& staged, MtlFlavour flavour = MtlFlavour::blender);

/// Stages `<stem>.gltf` and `<stem>.bin`: one node, one triangle primitive with POSITION
/// (float, min/max), NORMAL, TEXCOORD_0 (v flipped to glTF's top-left origin) and TANGENT
/// (xyz + handedness w, from tangent_frame.hpp, averaged per vertex) when the mesh has uvs,
/// uint32 indices, and a metallic-roughness material (metallic 0, roughness from ns,
/// baseColorFactor kd) with baseColorTexture and normalTexture referring to the PNGs by uri.
/// Vertices are split where uvs or uv handedness differ (glTF attributes are per vertex).
/// Throws core::Error like stage_obj().
void stage_gltf(const SurfaceMesh& mesh, const MaterialFiles& material, const std::string& stem,
                core::StagedFiles& staged);

/// Stages `<stem>.ply`, binary little-endian: float x y z, float nx ny nz, and uchar red
/// green blue when `linear_colors` is not empty (one linear RGB colour in [0,1] per vertex,
/// indexed like the mesh's vertices; written sRGB-encoded), faces as `uchar int
/// vertex_indices` plus `uchar float texcoord` (per-corner u v, seams kept) when the mesh has
/// uvs. Throws core::Error when the colour count differs from the vertex count.
void stage_ply(const SurfaceMesh& mesh, std::span<const glm::vec3> linear_colors,
               const std::string& stem, core::StagedFiles& staged);

/// stage_obj() into the folder of `obj_path` (which must exist) and commit; the stem is the
/// file name without its extension.
void write_obj(const SurfaceMesh& mesh, const MaterialFiles& material,
               const std::filesystem::path& obj_path, MtlFlavour flavour = MtlFlavour::blender);
/// stage_gltf() and commit, like write_obj().
void write_gltf(const SurfaceMesh& mesh, const MaterialFiles& material,
                const std::filesystem::path& gltf_path);
/// stage_ply() and commit, like write_obj().
void write_ply(const SurfaceMesh& mesh, std::span<const glm::vec3> linear_colors,
               const std::filesystem::path& ply_path);

}  // namespace texgen::surfaces
