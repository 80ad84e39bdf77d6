#pragma once
/// \file
/// The field of a surface synthesis, so the atlas bake (surfaces::texture_mesh) and the
/// preview show it like any other generator.

#include <memory>

#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"
#include "texgen/synthesis/surface/synthesize_surface.hpp"

namespace texgen::synthesis {

/// A field on any surface near the synthesis mesh (the mesh synthesised on): each sample's
/// closest point on the synthesis mesh, and for each corner of the triangle there the
/// exemplar looked up at the corner's coordinate plus the offset to the sample in the
/// corner's frame, blended by the barycentric weights (where neighbouring vertices are
/// coherent the three lookups coincide and the exemplar shows unblurred). Colour bilinear in
/// linear RGB; height (0..1 spans ±relief texels) with its gradient from the exemplar's
/// height differences or its normal map, turned into object space by each corner's frame.
/// Exemplar lookups clamp at its edges. A function of position alone, so atlas seams
/// cannot show. `relief` in texels, > 0.
std::unique_ptr<core::Field> make_surface_field(const Exemplar& exemplar,
                                                SurfaceSynthesis synthesis, double relief,
                                                nlohmann::json parameters);

}  // namespace texgen::synthesis
