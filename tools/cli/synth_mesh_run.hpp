#pragma once
/// \file
/// `texgen synth EXEMPLAR --mesh FILE`: the exemplar synthesised over the mesh's surface and
/// baked through the textured-mesh pipeline (surfaces/texturing/textured_mesh.hpp).

#include <string>

#include "global_options.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"
#include "texgen/synthesis/plane/settings.hpp"
#include "texgen/synthesis/surface/synthesize_surface.hpp"

namespace texgen::cli {

/// The mesh side of the `synth` command line.
struct SynthMeshRequest {
  std::string mesh;             ///< input mesh file
  std::string format;           ///< obj, gltf or ply
  std::string mtl = "blender";  ///< OBJ's MTL flavour: blender or spec (surfaces::MtlFlavour)
  core::TextureSetWriteOptions write;  ///< how the set's files are compressed
  int size = 1024;                     ///< atlas map edge, texels
  std::string output;                  ///< output folder
  std::string name;                    ///< file stem (default: the mesh's)
  nlohmann::json files;                ///< exemplar file names, for the manifest
};

/// Synthesises `exemplar` over the mesh with `options` (neighbourhood, levels, iterations,
/// occurrence weight and seed taken from `settings`), bakes it into the mesh's atlas and
/// writes the textured mesh with its set and quality report. Throws core::Error on bad
/// input; writes nothing then.
void run_synth_on_mesh(const SynthMeshRequest& request, const synthesis::Exemplar& exemplar,
                       const synthesis::SynthesisSettings& settings,
                       synthesis::SurfaceOptions options, const GlobalOptions& global);

}  // namespace texgen::cli
