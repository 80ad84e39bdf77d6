#pragma once
/// \file
/// `texgen rd SYSTEM --mesh FILE`: the pattern grown on the mesh's surface and baked through
/// the textured-mesh pipeline (surfaces/texturing/textured_mesh.hpp).

#include <string>

#include "global_options.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::cli {

/// The mesh side of the `rd` command line.
struct RdMeshRequest {
  std::string mesh;    ///< input mesh file
  std::string format;  ///< obj, gltf or ply
  std::string mtl;     ///< OBJ's MTL flavour: blender or spec (surfaces::MtlFlavour)
  core::TextureSetWriteOptions write;  ///< how the set's files are compressed
  int size = 1024;                     ///< atlas map edge, texels
  std::string output;                  ///< output folder
  std::string name;                    ///< file stem (default: the mesh's)
};

/// Grows `system` on the mesh, bakes it into the mesh's atlas and writes the textured mesh
/// with its set. Throws core::Error on bad input; writes nothing then.
void run_rd_on_mesh(const RdMeshRequest& request, const surfaces::rd::System& system,
                    const GlobalOptions& global);

}  // namespace texgen::cli
