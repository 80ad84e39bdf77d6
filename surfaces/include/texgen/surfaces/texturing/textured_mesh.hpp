#pragma once
/// \file
/// Mesh in, textured mesh out: repair, atlas (when the mesh has no uvs, or on request), bake
/// a field into the atlas, optionally displace, and stage the mesh with its texture set so
/// both land in one commit. The `texgen mesh` command and `texgen bench mesh` run this;
/// reaction-diffusion and surface synthesis will bake through it too (any core::Field).

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/surfaces/atlas/uv_atlas.hpp"
#include "texgen/surfaces/bake/atlas_bake.hpp"
#include "texgen/surfaces/displacement/displaced_mesh.hpp"
#include "texgen/surfaces/io/export.hpp"
#include "texgen/surfaces/mesh/repair.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// The textured-mesh file formats.
enum class MeshFormat { obj, gltf, ply };

/// Conservative peak bytes of texture_mesh() + stage_textured_mesh() for a `map_size`^2 map
/// and a mesh of `triangles` faces (with `displace`, refined up to `max_triangles`), program
/// included: the texture set and bake buffers per texel, the input mesh and atlas per input
/// triangle, the output mesh and its exported text per output triangle (the cap when
/// displaced). docs/reliability.md compares it with measured peaks.
long double textured_mesh_peak_bytes(int map_size, std::size_t triangles, bool displace,
                                     std::size_t max_triangles);

/// "obj", "gltf" or "ply" -> the format; throws core::Error listing the valid ones.
MeshFormat parse_mesh_format(const std::string& name);
const char* mesh_format_extension(MeshFormat format);  ///< ".obj", ".gltf", ".ply"

/// What texture_mesh() does.
struct TexturedMeshOptions {
  RepairOptions repair;          ///< safe repairs, always run
  AtlasOptions atlas;            ///< used when the mesh has no uvs or `reuv`
  bool reuv = false;             ///< replace existing uvs by a new atlas
  AtlasBakeOptions bake;         ///< map size and set name
  bool displace = false;         ///< tessellate and move vertices by the displacement map
  DisplaceOptions displacement;  ///< used with `displace`
};

/// The result: the mesh to write (displaced when asked), its maps and what each step did.
struct TexturedMesh {
  SurfaceMesh mesh;
  AtlasBake bake;
  RepairReport repair;
  std::optional<AtlasReport> atlas;  ///< set when an atlas was built
  AtlasReport uv_layout;             ///< measure_atlas() of the uvs baked into
  std::optional<DisplaceReport> displacement;
  double atlas_seconds = 0.0, bake_seconds = 0.0, displace_seconds = 0.0;
};

/// Runs the pipeline on `mesh` (taken by value: it is repaired and re-uv'd) with `threads`
/// workers (0 = all cores). The set's manifest gains "mesh" (source, counts), "repair",
/// "atlas"/"uv_layout" and "displacement" entries. Throws core::Error with the mesh's
/// source as subject when a step refuses the mesh.
TexturedMesh texture_mesh(SurfaceMesh mesh, const core::Field& field,
                          const TexturedMeshOptions& options, int threads,
                          core::Progress& progress);

/// Stages the texture set and `<stem>.<format>` (plus .mtl or .bin) into `staged`; an OBJ's
/// MTL names the maps by `mtl_flavour` (io/export.hpp). PLY gets per-vertex colours: the
/// basecolor map sampled at each vertex's first uv. The set's files are compressed as
/// `write` says (core::stage_texture_set).
void stage_textured_mesh(const TexturedMesh& textured, MeshFormat format, const std::string& stem,
                         core::StagedFiles& staged, MtlFlavour mtl_flavour = MtlFlavour::blender,
                         const core::TextureSetWriteOptions& write = {});

/// Records in a set's `manifest` the mesh file stage_textured_mesh() writes with the same
/// arguments: "mesh_file" = `<stem><extension>` and, for OBJ, "mtl_flavour" =
/// mtl_flavour_name().
void record_mesh_file(nlohmann::json& manifest, MeshFormat format, const std::string& stem,
                      MtlFlavour mtl_flavour);

/// Centre of `mesh`'s bounding box and the texture scale that maps its largest extent to 1
/// texture unit (so a design made over the unit tile looks alike on any mesh).
struct ObjectFrame {
  glm::dvec3 origin{0.0};
  double scale = 1.0;  ///< texture units per object unit
};
ObjectFrame unit_object_frame(const SurfaceMesh& mesh);

}  // namespace texgen::surfaces
