// TextureSetStream and stream_texture_set: a TBB pipeline whose parallel stage produces a
// band and encodes and compresses its three PNG bands, and whose serial stages append the
// bands to each file in order (the four files' stages run concurrently on different bands).

#include "texgen/core/texture_set_stream.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <optional>

#include <tbb/concurrent_queue.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "deflate_segment.hpp"
#include "exr_stream.hpp"
#include "map_encoding.hpp"
#include "png_stream.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texture_set_manifest.hpp"
#include "writeback.hpp"

namespace texgen::core {

namespace {

constexpr int kMaxSize = 32768;
/// Texels a band aims at: small enough that a band's buffers stay in cache-sized pieces
/// and many bands keep both cores busy, large enough that deflate sees long runs.
constexpr int kBandTexels = 65536;
constexpr int kMinBandRows = 8;

/// One band in flight: its float rows, encoded rows and compressed PNG bands.
struct Band {
  int index = 0;
  BandStorage storage;
  MapRows rows;
  std::vector<std::uint8_t> encoded;
  std::array<detail::PngBand, 3> png;  ///< basecolor, height, normal
};

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

struct TextureSetStream::Impl {
  StagedFiles& staged;
  std::string name;
  int width = 0;
  int height = 0;
  float amplitude = 0.0f;
  TextureSetWriteOptions options;
  int band_rows = 0;
  std::array<detail::PngLayout, 3> layouts;
  std::array<std::string, 4> file_names;
  std::vector<std::unique_ptr<detail::PngStream>> pngs;
  std::unique_ptr<detail::ExrStream> exr;
  std::vector<std::unique_ptr<detail::Writeback>> writebacks;  ///< the four files, in order
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  Impl(StagedFiles& s, std::string n) : staged(s), name(std::move(n)) {}

  /// Encodes the band's maps to file bytes and compresses the PNG bands. Thread-safe.
  void encode(Band& band) const {
    const int rows = band.rows.rows;
    const bool last = band.index == (height + band_rows - 1) / band_rows - 1;
    const auto texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(rows);
    const auto count = static_cast<int>(texels);
    if (band.encoded.size() < 3 * texels) band.encoded.resize(3 * texels);
    detail::encode_basecolor_values(band.rows.color, band.encoded.data(), 3 * count);
    detail::encode_png_band(layouts[0], band.encoded.data(), rows, last, band.png[0]);
    detail::encode_height_values(band.rows.height, amplitude, band.encoded.data(), count);
    detail::encode_png_band(layouts[1], band.encoded.data(), rows, last, band.png[1]);
    detail::encode_normal_values(band.rows.normal, band.encoded.data(), 3 * count);
    detail::encode_png_band(layouts[2], band.encoded.data(), rows, last, band.png[2]);
  }
};

void check_write_options(const TextureSetWriteOptions& options) {
  if (options.png_compression < detail::kMinDeflateLevel ||
      options.png_compression > detail::kMaxDeflateLevel) {
    throw Error("--png-compression " + std::to_string(options.png_compression),
                "must be a level from 0 (store) to 9 (smallest); 1-3 are fast (ISA-L), 4-9 zlib");
  }
  if (!detail::is_exr_compression(options.exr_compression)) {
    throw Error("--exr-compression " + options.exr_compression,
                "must be one of none, rle, zips, zip, piz (all lossless)");
  }
}

TextureSetStream::TextureSetStream(StagedFiles& staged, std::string name, int width, int height,
                                   float amplitude, const TextureSetWriteOptions& options)
    : impl_(std::make_unique<Impl>(staged, std::move(name))) {
  check_write_options(options);
  check_texture_set_name(impl_->name);
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    throw Error("texture set '" + impl_->name + "'",
                "its maps must be 1 to 32768 pixels wide and high, got " + std::to_string(width) +
                    "x" + std::to_string(height));
  }
  Impl& impl = *impl_;
  impl.width = width;
  impl.height = height;
  impl.amplitude = amplitude;
  impl.options = options;
  impl.band_rows = std::min(height, std::max(kMinBandRows, kBandTexels / width));
  const int level = options.png_compression;
  using detail::PngFilter;
  // Filters chosen by measurement on the granite set (docs/benchmarks.md): Paeth for the
  // colour and height, sub for the normal.
  impl.layouts[0] = {width, height, 3, 1, true, "sRGB", PngFilter::paeth, level};
  impl.layouts[1] = {width, height, 1, 2, false, "Linear", PngFilter::paeth, level};
  impl.layouts[2] = {width, height, 3, 1, false, "Linear", PngFilter::sub, level};
  impl.file_names = detail::texture_set_file_names(impl.name);
  // Staged up front: StagedFiles is not thread-safe.
  std::array<std::filesystem::path, 4> temporaries;
  for (std::size_t i = 0; i < 4; ++i) temporaries[i] = staged.stage(impl.file_names[i]);
  for (std::size_t i = 0; i < 3; ++i) {
    impl.pngs.push_back(std::make_unique<detail::PngStream>(temporaries[i], impl.layouts[i],
                                                            staged.final_path(impl.file_names[i])));
  }
  impl.exr =
      std::make_unique<detail::ExrStream>(temporaries[3], width, height, options.exr_compression,
                                          staged.final_path(impl.file_names[3]));
  for (const std::filesystem::path& temporary : temporaries) {
    impl.writebacks.push_back(std::make_unique<detail::Writeback>(temporary));
  }
}

TextureSetStream::~TextureSetStream() = default;

int TextureSetStream::width() const {
  return impl_->width;
}
int TextureSetStream::height() const {
  return impl_->height;
}
int TextureSetStream::band_rows() const {
  return impl_->band_rows;
}
int TextureSetStream::band_count() const {
  return (impl_->height + impl_->band_rows - 1) / impl_->band_rows;
}

nlohmann::json TextureSetStream::finish(nlohmann::json manifest) {
  Impl& impl = *impl_;
  nlohmann::json bytes = nlohmann::json::object();
  static constexpr const char* kKeys[] = {"basecolor", "height", "normal", "displacement"};
  for (std::size_t i = 0; i < 3; ++i) bytes[kKeys[i]] = impl.pngs[i]->finish();
  bytes[kKeys[3]] = impl.exr->finish();
  manifest = detail::complete_manifest(manifest, impl.name, impl.amplitude);
  manifest["file_bytes"] = bytes;
  manifest["compression"] = {{"png_level", impl.options.png_compression},
                             {"exr", impl.options.exr_compression}};
  if (!manifest["timings_ms"].is_object()) manifest["timings_ms"] = nlohmann::json::object();
  manifest["timings_ms"]["write_maps"] = milliseconds_since(impl.start);
  const std::string manifest_name = impl.name + ".json";
  const std::string text =
      manifest.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  detail::write_text_file(text, impl.staged.stage(manifest_name, StagedRole::marker),
                          impl.staged.final_path(manifest_name));
  return manifest;
}

void stream_texture_set(
    TextureSetStream& stream,
    const std::function<MapRows(int y, int rows, BandStorage& storage)>& produce) {
  TextureSetStream::Impl& impl = *stream.impl_;
  const int bands = stream.band_count();
  const int concurrency = std::max(1, tbb::this_task_arena::max_concurrency());
  const auto live = static_cast<std::size_t>(2 * concurrency + 2);
  // Bands are recycled, so their buffers are allocated (and page-faulted) only once.
  tbb::concurrent_queue<Band*> spare;
  std::vector<std::unique_ptr<Band>> pool;
  for (std::size_t i = 0; i < live; ++i) {
    pool.push_back(std::make_unique<Band>());
    spare.push(pool.back().get());
  }
  int next = 0;
  const auto source = [&](tbb::flow_control& control) -> Band* {
    if (next == bands) {
      control.stop();
      return nullptr;
    }
    Band* band = nullptr;
    if (!spare.try_pop(band)) throw Error("texture set stream", "no free band buffer");
    band->index = next++;
    return band;
  };
  const auto work = [&](Band* band) -> Band* {
    const int y = band->index * impl.band_rows;
    const int rows = std::min(impl.band_rows, impl.height - y);
    band->rows = produce(y, rows, band->storage);
    band->rows.y = y;
    band->rows.rows = rows;
    impl.encode(*band);
    return band;
  };
  // Every few bands the written bytes start on their way to disk, so the commit's fsync
  // finds little left to wait for.
  const auto writeback_due = [](const Band* band) { return band->index % 8 == 7; };
  const auto png_stage = [&](std::size_t map) {
    return [&impl, map, writeback_due](Band* band) -> Band* {
      impl.pngs[map]->append(band->png[map]);
      if (writeback_due(band)) {
        impl.pngs[map]->flush();
        impl.writebacks[map]->start();
      }
      return band;
    };
  };
  const auto exr_stage = [&](Band* band) {
    impl.exr->append(band->rows.y, band->rows.rows, band->rows.height);
    if (writeback_due(band)) impl.writebacks[3]->start();
    spare.push(band);
  };
  using tbb::filter_mode;
  tbb::parallel_pipeline(
      live, tbb::make_filter<void, Band*>(filter_mode::serial_in_order, source) &
                tbb::make_filter<Band*, Band*>(filter_mode::parallel, work) &
                tbb::make_filter<Band*, Band*>(filter_mode::serial_in_order, png_stage(0)) &
                tbb::make_filter<Band*, Band*>(filter_mode::serial_in_order, png_stage(1)) &
                tbb::make_filter<Band*, Band*>(filter_mode::serial_in_order, png_stage(2)) &
                tbb::make_filter<Band*, void>(filter_mode::serial_in_order, exr_stage));
}

}  // namespace texgen::core
