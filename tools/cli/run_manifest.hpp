#pragma once
/// \file
/// What every command records about its run in a texture set's manifest, and the one way a
/// textured mesh with its set is written (staged, then committed as a whole).

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "global_options.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::cli {

/// Sets "version", "seed", "tileable" and "command_line".
void record_run(nlohmann::json& manifest, std::uint64_t seed, bool tileable,
                const GlobalOptions& global);

/// Stages `textured` as `<stem>.<format>` with its set (compressed as `write` says, and
/// whatever `extra` stages beside it) into `folder` and commits all of it at once, on
/// global.threads workers.
void write_textured_mesh(const surfaces::TexturedMesh& textured, surfaces::MeshFormat format,
                         const std::string& stem, surfaces::MtlFlavour flavour,
                         const core::TextureSetWriteOptions& write, const std::string& folder,
                         const GlobalOptions& global,
                         const std::function<void(core::StagedFiles&)>& extra = {});

}  // namespace texgen::cli
