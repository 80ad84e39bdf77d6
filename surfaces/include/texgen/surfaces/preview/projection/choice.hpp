#pragma once
/// \file
/// How a texture set reaches a mesh in the preview: through the mesh's uvs, by triplanar
/// projection of its maps, or by evaluating its solid field at every hit (direct). Picks the
/// default for a set and mesh, refuses combinations that cannot work, and places the field
/// or the tile on the object as `texgen mesh` would.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/preview/projection/triplanar.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::surfaces {

enum class Projection {
  uv,         ///< the maps sampled at the mesh's uvs
  triplanar,  ///< the maps projected along x, y, z and blended (no uvs needed)
  direct,     ///< the solid field evaluated at each hit (no maps, no uvs needed)
};

/// "uv", "triplanar" or "direct"; throws core::Error listing the valid names.
Projection parse_projection(const std::string& name);
const char* projection_name(Projection projection);

/// True when the set's generator can be evaluated anywhere in space: "solid:<pattern>".
bool evaluable_anywhere(const nlohmann::json& manifest);

/// The projection used when none is asked for: uv when the mesh has uvs; otherwise direct
/// for a solid texture, triplanar for image-made sets (synthesis, reaction-diffusion tiles).
Projection default_projection(const nlohmann::json& manifest, bool mesh_has_uvs);

/// Throws core::Error (subject `mesh_name` or the option) when `projection` cannot show the
/// set on the mesh: uv on a mesh without uvs; direct for a set that is not a solid texture;
/// triplanar for a set baked into a mesh's uv atlas (its maps are not a tile).
void check_projection(Projection projection, const nlohmann::json& manifest, bool mesh_has_uvs,
                      const std::string& mesh_name);

/// Where the set's texture space lies on `mesh`: q = (p - origin) * scale texture units.
/// The manifest's "object_frame" (written by `texgen mesh`) when `use_recorded_frame` and
/// present; otherwise unit_object_frame(mesh) (bounding-box centre, largest extent = 1).
/// `texture_scale` > 0 replaces the scale (texture units per object unit); 0 keeps it.
/// Throws core::Error for a malformed object_frame or a negative / non-finite texture_scale.
ObjectFrame projection_frame(const nlohmann::json& manifest, const SurfaceMesh& mesh,
                             bool use_recorded_frame, double texture_scale);

/// Direct mode: the solid field the manifest describes ("generator": "solid:<pattern>",
/// "parameters" incl. seed and tile_period) placed by `frame` (core::ScaledField). Throws
/// core::Error naming `--direct` for other generators (check_projection).
std::unique_ptr<core::Field> direct_field(const nlohmann::json& manifest, const ObjectFrame& frame);

/// Triplanar placement of the set's tile: centred on frame.origin, one tile per
/// manifest "extent" texture units (the tile edge `texgen solid --extent` baked, default 1),
/// so the tile shows the same texture scale as direct mode with the same frame. A set that is
/// a `--region` crop (manifest "region" and "size") spans its share of the extent, width /
/// size wide and `aspect` = height / width, so its texels keep the whole image's scale.
/// `sharpness` 1..64 (throws core::Error otherwise).
TriplanarMapping triplanar_mapping(const nlohmann::json& manifest, const ObjectFrame& frame,
                                   double sharpness);

}  // namespace texgen::surfaces
