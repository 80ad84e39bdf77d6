// bake_atlas: checks the input, rasterises the mesh's uv atlas, evaluates the field at every
// owned texel, fills the gutters and assembles the texture set.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "bake/evaluate.hpp"
#include "bake/faces.hpp"
#include "bake/gutter_fill.hpp"
#include "bake/raster.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/bake/atlas_bake.hpp"

namespace texgen::surfaces {

namespace {

constexpr int kMaxSize = 16384;
constexpr int kMaxEdgeDilation = 64;
/// Bytes per texel while baking: 7 map floats, coverage float, owner face and kind, known
/// flag, and a third of the maps and flag again for the push-pull pyramid.
constexpr std::uint64_t kBytesPerTexel = 7 * 4 + 4 + 4 + 1 + 1 + 10;

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string mesh_name(const SurfaceMesh& mesh) {
  return "mesh '" + (mesh.source.empty() ? std::string("unnamed") : mesh.source) + "'";
}

void check_input(const core::Field& field, const SurfaceMesh& mesh, const AtlasBakeOptions& options,
                 int threads) {
  if (options.size < 1 || options.size > kMaxSize) {
    throw core::Error("atlas size " + std::to_string(options.size),
                      "must be from 1 to " + std::to_string(kMaxSize) + " texels");
  }
  if (options.edge_dilation < 0 || options.edge_dilation > kMaxEdgeDilation) {
    throw core::Error("edge dilation " + std::to_string(options.edge_dilation),
                      "must be from 0 to " + std::to_string(kMaxEdgeDilation) + " texels");
  }
  core::check_texture_set_name(options.name);
  if (threads < 0) {
    throw core::Error("thread count " + std::to_string(threads), "must be >= 0 (0 = all cores)");
  }
  if (mesh.mesh.n_faces() == 0) {
    throw core::Error(mesh_name(mesh), "has no faces: an atlas bake needs a triangle mesh");
  }
  if (!mesh.has_uvs) {
    throw core::Error(mesh_name(mesh),
                      "has no texture coordinates: give it uvs (or an automatic atlas) first");
  }
  const float amplitude = field.height_amplitude();
  if (!std::isfinite(amplitude) || amplitude < 0.0f) {
    throw core::Error("height amplitude of " + field.generator(),
                      "must be a finite number >= 0, got " + std::to_string(amplitude));
  }
}

void check_memory(int size) {
  const std::uint64_t needed =
      static_cast<std::uint64_t>(size) * static_cast<std::uint64_t>(size) * kBytesPerTexel;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return;  // unknown: let the allocation decide
  const std::uint64_t available =
      static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
  if (needed > available) {
    constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
    throw core::Error("atlas size " + std::to_string(size),
                      "baking it needs " + std::to_string(static_cast<double>(needed) / kGiB) +
                          " GiB but the machine has " +
                          std::to_string(static_cast<double>(available) / kGiB) +
                          " GiB; choose a smaller size");
  }
}

float* float_pixels(OIIO::ImageBuf& image, int size, int channels) {
  // Every texel gets written (evaluated or filled): no need to zero the memory first.
  image.reset(OIIO::ImageSpec(size, size, channels, OIIO::TypeDesc::FLOAT),
              OIIO::InitializePixels::No);
  auto* pixels = static_cast<float*>(image.localpixels());
  if (pixels == nullptr) {
    throw core::Error("atlas size " + std::to_string(size), "cannot allocate the maps");
  }
  return pixels;
}

/// 1 for covered, 0.5 for border, 0 for gutter texels; and the known mask for push-pull.
std::vector<std::uint8_t> write_coverage(const detail::TexelOwners& owners, float* coverage) {
  std::vector<std::uint8_t> known(owners.kind.size());
  for (std::size_t t = 0; t < owners.kind.size(); ++t) {
    const detail::TexelKind kind = owners.kind[t];
    coverage[t] = kind == detail::TexelKind::covered  ? 1.0f
                  : kind == detail::TexelKind::border ? 0.5f
                                                      : 0.0f;
    known[t] = kind == detail::TexelKind::gutter ? 0 : 1;
  }
  return known;
}

}  // namespace

AtlasBake bake_atlas(const core::Field& field, const SurfaceMesh& mesh,
                     const AtlasBakeOptions& options, int threads, core::Progress& progress) {
  const auto start = Clock::now();
  check_input(field, mesh, options, threads);
  check_memory(options.size);
  const int size = options.size;

  AtlasBake bake;
  bake.set.name = options.name;
  bake.set.height_amplitude = field.height_amplitude();
  const detail::AtlasMaps maps{float_pixels(bake.set.basecolor, size, 3),
                               float_pixels(bake.set.height, size, 1),
                               float_pixels(bake.set.normal, size, 3)};
  float* coverage = float_pixels(bake.coverage, size, 1);

  nlohmann::json timings = nlohmann::json::object();
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
  arena.execute([&] {
    auto phase = Clock::now();
    const std::vector<detail::BakeFace> faces = detail::collect_bake_faces(mesh.mesh, size);
    const detail::TexelOwners owners = detail::rasterise_atlas(faces, size, options.edge_dilation);
    timings["rasterise"] = milliseconds_since(phase);
    if (owners.covered + owners.border == 0) {
      throw core::Error(mesh_name(mesh),
                        "no triangle reaches a texel of the " + std::to_string(size) + "x" +
                            std::to_string(size) +
                            " atlas: uvs must lie in [0, 1]^2 and triangles need uv area");
    }
    bake.covered_texels = owners.covered;
    bake.border_texels = owners.border;

    phase = Clock::now();
    detail::evaluate_atlas(field, faces, owners, maps, progress);
    timings["evaluate"] = milliseconds_since(phase);

    phase = Clock::now();
    const std::vector<std::uint8_t> known = write_coverage(owners, coverage);
    const std::size_t texels = known.size();
    const detail::FillPlane planes[] = {{maps.color, 3}, {maps.height, 1}, {maps.normal, 3}};
    detail::push_pull_fill(planes, size, size, known);
    detail::renormalize_filled({maps.normal, 3 * texels}, known);
    timings["gutter_fill"] = milliseconds_since(phase);
  });

  const std::size_t texels = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
  timings["bake"] = milliseconds_since(start);
  bake.set.manifest = {
      {"generator", field.generator()},
      {"parameters", field.parameters()},
      {"size", size},
      {"domain", "uv_atlas"},
      {"mesh",
       {{"source", mesh.source},
        {"vertices", mesh.mesh.n_vertices()},
        {"faces", mesh.mesh.n_faces()}}},
      {"edge_dilation", options.edge_dilation},
      {"overlap", "lowest face index wins"},
      {"gutter_fill", "push-pull"},
      {"texels",
       {{"covered", bake.covered_texels},
        {"border", bake.border_texels},
        {"gutter", texels - bake.covered_texels - bake.border_texels}}},
      {"timings_ms", timings},
  };
  return bake;
}

}  // namespace texgen::surfaces
