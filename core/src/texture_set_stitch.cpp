// stitch_texture_set: tile sets checked against each other, then each map streamed row by row
// from the tiles into one file.

#include "texgen/core/texture_set_stitch.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "texgen/core/error.hpp"
#include "texgen/core/srgb.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/texture_set_stream.hpp"
#include "texgen/core/tile_domain.hpp"
#include "texture_set_manifest.hpp"

namespace texgen::core {

namespace {

namespace fs = std::filesystem;

/// How each map file of a tile is stored: checked against the writer's formats.
struct MapFormat {
  const char* map;
  int channels;
  OIIO::TypeDesc type;
};
constexpr std::array<MapFormat, 4> kFormats = {{{"basecolor", 3, OIIO::TypeDesc::UINT8},
                                                {"height", 1, OIIO::TypeDesc::UINT16},
                                                {"normal", 3, OIIO::TypeDesc::UINT8},
                                                {"displacement", 1, OIIO::TypeDesc::FLOAT}}};

/// Keys that differ from tile to tile of one image.
constexpr std::array<const char*, 5> kPerTileKeys = {"region", "command_line", "timings_ms",
                                                     "stitched_from", "file_bytes"};

struct Tile {
  fs::path folder;
  fs::path manifest_path;
  nlohmann::json manifest;
  PixelRegion region;
};

std::string region_text(const PixelRegion& r) {
  return std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) + "," +
         std::to_string(r.height);
}

int whole_number(const nlohmann::json& object, const char* key, const fs::path& manifest) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number_integer()) {
    throw Error(manifest.string(), std::string("has no whole number \"") + key +
                                       "\"; is it a tile set written with --region?");
  }
  return object[key].get<int>();
}

/// The tile set in `folder`, or nothing when the folder holds no manifest.
std::optional<Tile> read_tile(const fs::path& folder) {
  std::vector<fs::path> manifests;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const fs::path& path = entry.path();
    if (path.extension() == ".json" && path.filename().string().front() != '.') {
      manifests.push_back(path);
    }
  }
  if (manifests.empty()) return std::nullopt;
  if (manifests.size() > 1) {
    throw Error(folder.string(), "holds " + std::to_string(manifests.size()) +
                                     " manifests; a tile folder holds one set");
  }
  Tile tile;
  tile.folder = folder;
  tile.manifest_path = manifests.front();
  tile.manifest = detail::read_manifest_file(tile.manifest_path);
  const nlohmann::json& region = tile.manifest.is_object() && tile.manifest.contains("region")
                                     ? tile.manifest["region"]
                                     : nlohmann::json();
  tile.region = {whole_number(region, "x", tile.manifest_path),
                 whole_number(region, "y", tile.manifest_path),
                 whole_number(region, "width", tile.manifest_path),
                 whole_number(region, "height", tile.manifest_path)};
  whole_number(tile.manifest, "size", tile.manifest_path);
  for (const MapFormat& format : kFormats) {
    if (!tile.manifest.contains("files") || !tile.manifest["files"].contains(format.map) ||
        !tile.manifest["files"][format.map].is_string()) {
      throw Error(tile.manifest_path.string(),
                  std::string("names no ") + format.map + " file under \"files\"");
    }
  }
  return tile;
}

std::vector<Tile> read_tiles(const fs::path& tiles_folder) {
  std::error_code error;
  if (!fs::is_directory(tiles_folder, error)) {
    throw Error(tiles_folder.string(), "is not a folder of tile sets");
  }
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(tiles_folder, error)) {
    if (entry.is_directory() && entry.path().filename().string().front() != '.') {
      folders.push_back(entry.path());
    }
  }
  std::sort(folders.begin(), folders.end());
  std::vector<Tile> tiles;
  for (const fs::path& folder : folders) {
    if (std::optional<Tile> tile = read_tile(folder)) tiles.push_back(std::move(*tile));
  }
  if (tiles.empty()) {
    throw Error(tiles_folder.string(),
                "holds no tile sets (expected one subfolder per tile, written with --region, "
                "e.g. by the jobs of `texgen solid --tiles N --emit-jobs F`)");
  }
  return tiles;
}

nlohmann::json shared_part(nlohmann::json manifest) {
  for (const char* key : kPerTileKeys) manifest.erase(key);
  return manifest;
}

/// Every tile came from the same command but for its region.
void check_same_image(const std::vector<Tile>& tiles) {
  const nlohmann::json reference = shared_part(tiles.front().manifest);
  for (const Tile& tile : tiles) {
    const nlohmann::json shared = shared_part(tile.manifest);
    if (shared == reference) continue;
    std::string key;
    for (const auto& [name, value] : reference.items()) {
      if (!shared.contains(name) || shared[name] != value) key = name;
    }
    for (const auto& [name, value] : shared.items()) {
      if (!reference.contains(name)) key = name;
    }
    throw Error(tile.manifest_path.string(),
                "differs from " + tiles.front().manifest_path.string() + " in \"" + key +
                    "\"; every tile must come from the same command with another --region");
  }
}

bool covers(const PixelRegion& r, int x, int y) {
  return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
}

/// The tiles cover the size x size image exactly once.
void check_coverage(const std::vector<Tile>& tiles, int size) {
  std::uint64_t area = 0;
  for (const Tile& tile : tiles) {
    const PixelRegion& r = tile.region;
    if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0 || r.x + r.width > size ||
        r.y + r.height > size) {
      throw Error(tile.manifest_path.string(), "region " + region_text(r) + " is not inside the " +
                                                   std::to_string(size) + " px image");
    }
    area += static_cast<std::uint64_t>(r.width) * static_cast<std::uint64_t>(r.height);
  }
  for (std::size_t a = 0; a < tiles.size(); ++a) {
    for (std::size_t b = a + 1; b < tiles.size(); ++b) {
      const PixelRegion& p = tiles[a].region;
      const PixelRegion& q = tiles[b].region;
      if (p.x < q.x + q.width && q.x < p.x + p.width && p.y < q.y + q.height &&
          q.y < p.y + p.height) {
        throw Error(tiles[b].folder.string(), "overlaps " + tiles[a].folder.string() +
                                                  " (regions " + region_text(q) + " and " +
                                                  region_text(p) + ")");
      }
    }
  }
  const std::uint64_t full = static_cast<std::uint64_t>(size) * static_cast<std::uint64_t>(size);
  if (area == full) return;
  // Some pixel next to a tile's corner (or the origin) is uncovered: name it.
  std::vector<std::pair<int, int>> candidates = {{0, 0}};
  for (const Tile& tile : tiles) {
    const PixelRegion& r = tile.region;
    candidates.push_back({r.x + r.width, r.y});
    candidates.push_back({r.x, r.y + r.height});
    candidates.push_back({0, r.y + r.height});
    candidates.push_back({r.x + r.width, 0});
  }
  std::string where;
  for (const std::pair<int, int>& candidate : candidates) {
    const int x = candidate.first;
    const int y = candidate.second;
    if (x >= size || y >= size) continue;
    if (std::none_of(tiles.begin(), tiles.end(),
                     [&](const Tile& t) { return covers(t.region, x, y); })) {
      where = "; pixel " + std::to_string(x) + "," + std::to_string(y) + " is in none";
      break;
    }
  }
  throw Error("the tiles", "cover " + std::to_string(area) + " of the image's " +
                               std::to_string(full) + " pixels" + where +
                               " (a tile is missing or was not written)");
}

fs::path map_path(const Tile& tile, const char* map) {
  return tile.folder / tile.manifest["files"][map].get<std::string>();
}

/// Every tile holds every map at its region's size, stored as the writer stores it.
void check_map_files(const std::vector<Tile>& tiles) {
  for (const Tile& tile : tiles) {
    for (const MapFormat& format : kFormats) {
      const fs::path path = map_path(tile, format.map);
      auto input = OIIO::ImageInput::open(path.string());
      if (!input) {
        throw Error(path.string(), "cannot be read (" + OIIO::geterror() +
                                       "); the tile set is incomplete: run its job again");
      }
      const OIIO::ImageSpec& spec = input->spec();
      if (spec.width != tile.region.width || spec.height != tile.region.height) {
        throw Error(path.string(), "is " + std::to_string(spec.width) + "x" +
                                       std::to_string(spec.height) + " px, its region " +
                                       region_text(tile.region) + " says otherwise");
      }
      if (spec.nchannels != format.channels || spec.format != format.type) {
        throw Error(path.string(), "is not stored as texgen writes a " + std::string(format.map) +
                                       " map (" + std::to_string(format.channels) +
                                       " channels of " + format.type.c_str() + ")");
      }
    }
  }
}

/// The stored 8-bit sRGB value k back to the linear value the writer encodes to k again.
float srgb8_to_linear(int k) {
  return static_cast<float>(srgb_to_linear(k / 255.0));
}

/// Reads rows of the tiles' files on demand (one reader at a time), keeping each file open
/// until all its rows were read, and turns them back into the floats the writer encodes to
/// the same bytes: sRGB colour inverted exactly, heights from the float displacement map,
/// normals from their 8-bit values.
class TileRows {
 public:
  TileRows(const std::vector<Tile>& tiles, int size) : tiles_(tiles), size_(size) {
    inputs_.resize(tiles.size());
    rows_read_.assign(tiles.size(), 0);
    for (int k = 0; k < 256; ++k) srgb_[static_cast<std::size_t>(k)] = srgb8_to_linear(k);
  }

  MapRows read(int y, int rows, BandStorage& storage) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto texels = static_cast<std::size_t>(size_) * static_cast<std::size_t>(rows);
    storage.color.resize(3 * texels);
    storage.height.resize(texels);
    storage.normal.resize(3 * texels);
    for (std::size_t t = 0; t < tiles_.size(); ++t) {
      const PixelRegion& r = tiles_[t].region;
      const int y0 = std::max(y, r.y);
      const int y1 = std::min(y + rows, r.y + r.height);
      if (y0 >= y1) continue;
      read_tile(t, y0, y1, y, storage);
      rows_read_[t] += y1 - y0;
      if (rows_read_[t] >= r.height) inputs_[t] = {};  // done: close its files
    }
    return {y, rows, storage.color.data(), storage.height.data(), storage.normal.data()};
  }

 private:
  OIIO::ImageInput& input(std::size_t tile, std::size_t map) {
    std::unique_ptr<OIIO::ImageInput>& slot = inputs_[tile][map];
    if (!slot) {
      const fs::path path = map_path(tiles_[tile], kFormats[map].map);
      slot = OIIO::ImageInput::open(path.string());
      if (!slot) throw Error(path.string(), "cannot be read: " + OIIO::geterror());
    }
    return *slot;
  }

  void read_rows(std::size_t tile, std::size_t map, int y0, int y1, void* data) {
    const PixelRegion& r = tiles_[tile].region;
    OIIO::ImageInput& in = input(tile, map);
    if (!in.read_scanlines(0, 0, y0 - r.y, y1 - r.y, 0, 0, kFormats[map].channels,
                           kFormats[map].type, data)) {
      throw Error(map_path(tiles_[tile], kFormats[map].map).string(),
                  "cannot be read: " + in.geterror());
    }
  }

  void read_tile(std::size_t tile, int y0, int y1, int band_y, BandStorage& storage) {
    const PixelRegion& r = tiles_[tile].region;
    const auto width = static_cast<std::size_t>(r.width);
    const auto count = width * static_cast<std::size_t>(y1 - y0);
    color_.resize(3 * count);
    read_rows(tile, 0, y0, y1, color_.data());
    normal_.resize(3 * count);
    read_rows(tile, 2, y0, y1, normal_.data());
    height_.resize(count);
    read_rows(tile, 3, y0, y1, height_.data());
    for (int y = y0; y < y1; ++y) {
      const std::size_t source = static_cast<std::size_t>(y - y0) * width;
      const std::size_t target =
          static_cast<std::size_t>(y - band_y) * static_cast<std::size_t>(size_) +
          static_cast<std::size_t>(r.x);
      for (std::size_t i = 0; i < width; ++i) {
        storage.height[target + i] = height_[source + i];
        for (std::size_t c = 0; c < 3; ++c) {
          storage.color[3 * (target + i) + c] = srgb_[color_[3 * (source + i) + c]];
          storage.normal[3 * (target + i) + c] =
              (static_cast<float>(normal_[3 * (source + i) + c]) / 255.0f - 0.5f) * 2.0f;
        }
      }
    }
  }

  const std::vector<Tile>& tiles_;
  int size_;
  std::mutex mutex_;
  std::vector<std::array<std::unique_ptr<OIIO::ImageInput>, 4>> inputs_;
  std::vector<int> rows_read_;
  std::array<float, 256> srgb_{};
  std::vector<std::uint8_t> color_, normal_;
  std::vector<float> height_;
};

/// The tiles' write options, as their manifests record them (the defaults when absent).
TextureSetWriteOptions write_options_of(const Tile& tile) {
  TextureSetWriteOptions options;
  const nlohmann::json& compression = tile.manifest.value("compression", nlohmann::json());
  if (compression.is_object()) {
    options.png_compression = compression.value("png_level", options.png_compression);
    options.exr_compression = compression.value("exr", options.exr_compression);
  }
  return options;
}

float amplitude_of(const Tile& tile) {
  const nlohmann::json& encoding = tile.manifest.value("height_encoding", nlohmann::json());
  if (!encoding.is_object() || !encoding.contains("amplitude") ||
      !encoding["amplitude"].is_number()) {
    throw Error(tile.manifest_path.string(), "has no \"height_encoding\".\"amplitude\"");
  }
  return encoding["amplitude"].get<float>();
}

}  // namespace

StitchedSet stitch_texture_set(const fs::path& tiles_folder, const fs::path& output_folder,
                               const nlohmann::json& manifest_additions) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Tile> tiles = read_tiles(tiles_folder);
  check_same_image(tiles);
  const int size = tiles.front().manifest["size"].get<int>();
  check_coverage(tiles, size);
  check_map_files(tiles);

  StitchedSet result;
  result.name = tiles.front().manifest_path.stem().string();
  result.size = size;
  result.tiles = static_cast<int>(tiles.size());
  check_texture_set_name(result.name);
  const TextureSetWriteOptions options = write_options_of(tiles.front());
  check_write_options(options);
  const float amplitude = amplitude_of(tiles.front());
  prepare_output_folder(output_folder);
  StagedFiles staged(output_folder);
  TextureSetStream stream(staged, result.name, size, size, amplitude, options);
  TileRows rows(tiles, size);
  stream_texture_set(
      stream, [&](int y, int count, BandStorage& storage) { return rows.read(y, count, storage); });

  nlohmann::json manifest = tiles.front().manifest;
  for (const char* key : kPerTileKeys) manifest.erase(key);
  manifest["region"] = {{"x", 0}, {"y", 0}, {"width", size}, {"height", size}};
  manifest["stitched_from"] = {{"tiles", result.tiles}, {"folder", tiles_folder.string()}};
  manifest["timings_ms"] = {
      {"stitch", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count()}};
  if (manifest_additions.is_object()) manifest.update(manifest_additions);
  stream.finish(manifest);
  staged.commit();
  result.manifest_path = output_folder / (result.name + ".json");
  return result;
}

}  // namespace texgen::core
