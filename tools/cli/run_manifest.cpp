#include "run_manifest.hpp"

#include <tbb/task_arena.h>

namespace texgen::cli {

void record_run(nlohmann::json& manifest, std::uint64_t seed, bool tileable,
                const GlobalOptions& global) {
  manifest["version"] = TEXGEN_VERSION;
  manifest["seed"] = seed;
  manifest["tileable"] = tileable;
  manifest["command_line"] = global.command_line;
}

void write_textured_mesh(const surfaces::TexturedMesh& textured, surfaces::MeshFormat format,
                         const std::string& stem, surfaces::MtlFlavour flavour,
                         const core::TextureSetWriteOptions& write, const std::string& folder,
                         const GlobalOptions& global,
                         const std::function<void(core::StagedFiles&)>& extra) {
  tbb::task_arena arena(global.arena_threads());
  arena.execute([&] {
    core::StagedFiles staged(folder);
    surfaces::stage_textured_mesh(textured, format, stem, staged, flavour, write);
    if (extra) extra(staged);
    staged.commit();
  });
}

}  // namespace texgen::cli
