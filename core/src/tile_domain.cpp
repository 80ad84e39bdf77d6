// bake_tile: evaluates a field over a (region of a) square tile in parallel, row chunk by
// row chunk, into colour, height and normal maps.

#include "texgen/core/tile_domain.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/core/tangent_space_normal.hpp"
#include "texgen/core/texture_set_stream.hpp"

namespace texgen::core {

namespace {

constexpr int kMaxSize = 32768;
/// Samples handed to Field::evaluate at once: long enough for SIMD batches, short enough
/// to stay in cache.
constexpr int kChunk = 256;
/// Bytes per texel of the three float maps (3 + 1 + 3 channels).
constexpr std::uint64_t kBytesPerTexel = 7 * sizeof(float);

std::string region_text(const PixelRegion& r) {
  return std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) + "," +
         std::to_string(r.height);
}

/// The region to render: checked against the image, the empty region meaning all of it.
PixelRegion resolve_region(const TileDomain& domain) {
  if (domain.size < 1 || domain.size > kMaxSize) {
    throw Error("tile size " + std::to_string(domain.size),
                "must be from 1 to " + std::to_string(kMaxSize) + " pixels");
  }
  if (!std::isfinite(domain.extent) || domain.extent <= 0.0) {
    throw Error("tile extent " + std::to_string(domain.extent),
                "must be a finite number > 0 (object units)");
  }
  if (!std::isfinite(domain.z)) {
    throw Error("tile plane z", "must be a finite number (object units)");
  }
  const PixelRegion& r = domain.region;
  if (r.width == 0 && r.height == 0) {
    return PixelRegion{0, 0, domain.size, domain.size};
  }
  const auto size = static_cast<std::int64_t>(domain.size);
  if (r.x < 0 || r.y < 0 || r.width < 1 || r.height < 1 ||
      static_cast<std::int64_t>(r.x) + r.width > size ||
      static_cast<std::int64_t>(r.y) + r.height > size) {
    throw Error("region " + region_text(r),
                "x,y,width,height must have width and height >= 1 and lie inside the " +
                    std::to_string(domain.size) + "x" + std::to_string(domain.size) + " image");
  }
  return r;
}

void check_memory(const PixelRegion& region) {
  const std::uint64_t needed = static_cast<std::uint64_t>(region.width) *
                               static_cast<std::uint64_t>(region.height) * kBytesPerTexel;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) {
    return;  // unknown: let the allocation decide
  }
  const std::uint64_t available =
      static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
  if (needed > available) {
    constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
    throw Error("region " + region_text(region),
                "its maps need " + std::to_string(static_cast<double>(needed) / kGiB) +
                    " GiB but the machine has " +
                    std::to_string(static_cast<double>(available) / kGiB) +
                    " GiB; render it in smaller regions");
  }
}

/// Central differences over half a texel along the tangent frame, for fields without an
/// analytic gradient. Uses only field evaluations, so any region still equals the same crop
/// of the whole image.
void fill_numeric_gradients(const Field& field, std::span<const SurfaceSample> samples,
                            std::span<FieldSample> out) {
  const std::size_t n = samples.size();
  std::vector<SurfaceSample> shifted(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const SurfaceSample& s = samples[i];
    const double step = 0.5 * static_cast<double>(s.footprint);
    const glm::dvec3 t = glm::dvec3(s.tangent) * step;
    const glm::dvec3 b = glm::dvec3(s.bitangent) * step;
    for (std::size_t k = 0; k < 4; ++k) {
      shifted[4 * i + k] = s;
    }
    shifted[4 * i + 0].position += t;
    shifted[4 * i + 1].position -= t;
    shifted[4 * i + 2].position += b;
    shifted[4 * i + 3].position -= b;
  }
  std::vector<FieldSample> values(4 * n);
  field.evaluate(shifted, values);
  for (std::size_t i = 0; i < n; ++i) {
    const float step = samples[i].footprint;  // distance between the +/- samples
    const float du = (values[4 * i + 0].height - values[4 * i + 1].height) / step;
    const float dv = (values[4 * i + 2].height - values[4 * i + 3].height) / step;
    out[i].height_gradient = samples[i].tangent * du + samples[i].bitangent * dv;
  }
}

/// Everything one row chunk needs to know to build its samples and store its results.
struct TileLayout {
  PixelRegion region;
  int size = 0;
  double extent = 0.0;
  double z = 0.0;
  float footprint = 0.0f;
};

SurfaceSample sample_at(const TileLayout& layout, int i, int j) {
  const double size = static_cast<double>(layout.size);
  const double u = (static_cast<double>(i) + 0.5) / size;
  const double v = 1.0 - (static_cast<double>(j) + 0.5) / size;
  SurfaceSample sample;
  sample.position = glm::dvec3(u * layout.extent, v * layout.extent, layout.z);
  sample.uv = glm::vec2(static_cast<float>(u), static_cast<float>(v));
  sample.footprint = layout.footprint;
  return sample;  // normal +Z, tangent +X, bitangent +Y by default
}

struct MapPointers {
  float* color;
  float* height;
  float* normal;
};

/// Renders region row `row` (region-relative) into row `store_row` of the maps.
void bake_row(const Field& field, const TileLayout& layout, int row, int store_row,
              const MapPointers& maps, std::vector<SurfaceSample>& samples,
              std::vector<FieldSample>& results) {
  const int width = layout.region.width;
  const int j = layout.region.y + row;
  for (int start = 0; start < width; start += kChunk) {
    const int count = std::min(kChunk, width - start);
    const auto n = static_cast<std::size_t>(count);
    for (int c = 0; c < count; ++c) {
      samples[static_cast<std::size_t>(c)] = sample_at(layout, layout.region.x + start + c, j);
    }
    const std::span<const SurfaceSample> in(samples.data(), n);
    const std::span<FieldSample> out(results.data(), n);
    field.evaluate(in, out);
    if (!field.has_analytic_gradient()) {
      fill_numeric_gradients(field, in, out);
    }
    const std::size_t first =
        static_cast<std::size_t>(store_row) * static_cast<std::size_t>(width) +
        static_cast<std::size_t>(start);
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t texel = first + c;
      const glm::vec3 normal = tangent_space_normal(out[c].height_gradient, in[c]);
      for (std::size_t k = 0; k < 3; ++k) {
        maps.color[3 * texel + k] = out[c].color[static_cast<glm::length_t>(k)];
        maps.normal[3 * texel + k] = normal[static_cast<glm::length_t>(k)];
      }
      maps.height[texel] = out[c].height;
    }
  }
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void check_bake(const Field& field, int threads) {
  if (threads < 0) {
    throw Error("thread count " + std::to_string(threads), "must be >= 0 (0 = all cores)");
  }
  const float amplitude = field.height_amplitude();
  if (!std::isfinite(amplitude) || amplitude < 0.0f) {
    throw Error("height amplitude of " + field.generator(),
                "must be a finite number >= 0, got " + std::to_string(amplitude));
  }
}

TileLayout tile_layout(const TileDomain& domain, const PixelRegion& region) {
  return TileLayout{region, domain.size, domain.extent, domain.z,
                    static_cast<float>(domain.extent / static_cast<double>(domain.size))};
}

nlohmann::json bake_manifest(const Field& field, const TileDomain& domain,
                             const PixelRegion& region) {
  return {
      {"generator", field.generator()},
      {"parameters", field.parameters()},
      {"size", domain.size},
      {"region",
       {{"x", region.x}, {"y", region.y}, {"width", region.width}, {"height", region.height}}},
      {"extent", domain.extent},
      {"z", domain.z},
  };
}

}  // namespace

TextureSet bake_tile(const Field& field, const TileDomain& domain, int threads,
                     Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const PixelRegion region = resolve_region(domain);
  check_bake(field, threads);
  const float amplitude = field.height_amplitude();
  check_memory(region);

  TextureSet set;
  set.height_amplitude = amplitude;
  set.basecolor.reset(OIIO::ImageSpec(region.width, region.height, 3, OIIO::TypeDesc::FLOAT));
  set.height.reset(OIIO::ImageSpec(region.width, region.height, 1, OIIO::TypeDesc::FLOAT));
  set.normal.reset(OIIO::ImageSpec(region.width, region.height, 3, OIIO::TypeDesc::FLOAT));
  const MapPointers maps{static_cast<float*>(set.basecolor.localpixels()),
                         static_cast<float*>(set.height.localpixels()),
                         static_cast<float*>(set.normal.localpixels())};
  if (maps.color == nullptr || maps.height == nullptr || maps.normal == nullptr) {
    throw Error("region " + region_text(region), "cannot allocate the maps");
  }

  const TileLayout layout = tile_layout(domain, region);
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, region.height),
                      [&](const tbb::blocked_range<int>& rows) {
                        const auto chunk = static_cast<std::size_t>(kChunk);
                        std::vector<SurfaceSample> samples(chunk);
                        std::vector<FieldSample> results(chunk);
                        for (int row = rows.begin(); row != rows.end(); ++row) {
                          bake_row(field, layout, row, row, maps, samples, results);
                          progress.advance(1);
                        }
                      });
  });

  set.manifest = bake_manifest(field, domain, region);
  set.manifest["timings_ms"] = {{"bake", milliseconds_since(start)}};
  return set;
}

nlohmann::json bake_tile_into(const Field& field, const TileDomain& domain, int threads,
                              Progress& progress, TextureSetStream& stream) {
  const auto start = std::chrono::steady_clock::now();
  const PixelRegion region = resolve_region(domain);
  check_bake(field, threads);
  if (stream.width() != region.width || stream.height() != region.height) {
    throw Error("region " + region_text(region),
                "differs in size from the texture set stream it is baked into");
  }
  const TileLayout layout = tile_layout(domain, region);
  const auto width = static_cast<std::size_t>(region.width);
  std::atomic<std::int64_t> bake_ns{0};
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
  arena.execute([&] {
    stream_texture_set(stream, [&](int y, int rows, BandStorage& storage) {
      const auto band_start = std::chrono::steady_clock::now();
      const std::size_t texels = width * static_cast<std::size_t>(rows);
      storage.color.resize(3 * texels);
      storage.height.resize(texels);
      storage.normal.resize(3 * texels);
      const MapPointers maps{storage.color.data(), storage.height.data(), storage.normal.data()};
      thread_local std::vector<SurfaceSample> samples(static_cast<std::size_t>(kChunk));
      thread_local std::vector<FieldSample> results(static_cast<std::size_t>(kChunk));
      for (int r = 0; r < rows; ++r) {
        bake_row(field, layout, y + r, r, maps, samples, results);
        progress.advance(1);
      }
      bake_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(
                     std::chrono::steady_clock::now() - band_start)
                     .count();
      return MapRows{y, rows, maps.color, maps.height, maps.normal};
    });
  });
  nlohmann::json manifest = bake_manifest(field, domain, region);
  manifest["timings_ms"] = {{"bake_and_write", milliseconds_since(start)},
                            {"bake", static_cast<double>(bake_ns.load()) * 1e-6}};
  return manifest;
}

}  // namespace texgen::core
