#include "surface_points.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

#include "texgen/core/field.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/atlas/uv_atlas.hpp"
#include "texgen/surfaces/bake/atlas_bake.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/mesh/repair.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::bench {
namespace {

/// A field that keeps the positions it is asked about, in the order asked (bake on one
/// thread for atlas order), and answers a flat grey.
class RecordingField final : public core::Field {
 public:
  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    const std::lock_guard lock(mutex_);
    for (const core::SurfaceSample& sample : samples) positions_.push_back(sample.position);
    std::fill(out.begin(), out.end(), core::FieldSample{});
  }
  float height_amplitude() const override { return 1.0f; }
  std::string generator() const override { return "bench:texel-positions"; }
  nlohmann::json parameters() const override { return nlohmann::json::object(); }

  std::vector<glm::dvec3> take() {
    const std::lock_guard lock(mutex_);
    return std::move(positions_);
  }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<glm::dvec3> positions_;
};

}  // namespace

SurfacePoints atlas_texel_points(const std::string& mesh_path, std::size_t count) {
  SurfacePoints result;
  surfaces::SurfaceMesh mesh;
  if (mesh_path.empty()) {
    mesh = surfaces::build_surface_mesh(surfaces::make_torus(96, 48));
    result.source = "built-in torus";
  } else {
    mesh = surfaces::import_mesh(mesh_path);
    surfaces::repair(mesh);
    result.source = mesh_path;
  }
  const surfaces::ObjectFrame frame = surfaces::unit_object_frame(mesh);

  // Sizes 256, 384, 512, 768, ...: the first whose atlas yields `count` texels.
  std::vector<glm::dvec3> positions;
  for (int size = 256; positions.size() < count;
       size = size % 3 == 0 ? size / 3 * 4 : size / 2 * 3) {
    surfaces::SurfaceMesh atlased = mesh;
    surfaces::AtlasOptions atlas_options;
    atlas_options.map_size = size;
    surfaces::build_atlas(atlased, atlas_options, core::Progress::silent());
    RecordingField field;
    surfaces::AtlasBakeOptions bake_options;
    bake_options.size = size;
    surfaces::bake_atlas(field, atlased, bake_options, 1, core::Progress::silent());
    positions = field.take();
    result.atlas_size = size;
  }
  positions.resize(count);
  result.points.x.resize(count);
  result.points.y.resize(count);
  result.points.z.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::dvec3 p = (positions[i] - frame.origin) * frame.scale;
    result.points.x[i] = p.x;
    result.points.y[i] = p.y;
    result.points.z[i] = p.z;
  }
  return result;
}

}  // namespace texgen::bench
