// stitch_texture_set: tile sets checked against each other, then each map streamed row by row
// from the tiles into one file.

#include "texgen/core/texture_set_stitch.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <tbb/parallel_for_each.h>

#include "image_file.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/tile_domain.hpp"

namespace texgen::core {

namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 4> kMaps = {"basecolor", "height", "normal", "displacement"};

/// Keys that differ from tile to tile of one image.
constexpr std::array<const char*, 4> kPerTileKeys = {"region", "command_line", "timings_ms",
                                                     "stitched_from"};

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
  std::ifstream file(tile.manifest_path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  tile.manifest = nlohmann::json::parse(text.str(), nullptr, false);
  if (tile.manifest.is_discarded() || !tile.manifest.is_object()) {
    throw Error(tile.manifest_path.string(), "is not a JSON object (a texture set manifest)");
  }
  const nlohmann::json& region = tile.manifest.is_object() && tile.manifest.contains("region")
                                     ? tile.manifest["region"]
                                     : nlohmann::json();
  tile.region = {whole_number(region, "x", tile.manifest_path),
                 whole_number(region, "y", tile.manifest_path),
                 whole_number(region, "width", tile.manifest_path),
                 whole_number(region, "height", tile.manifest_path)};
  whole_number(tile.manifest, "size", tile.manifest_path);
  for (const char* map : kMaps) {
    if (!tile.manifest.contains("files") || !tile.manifest["files"].contains(map) ||
        !tile.manifest["files"][map].is_string()) {
      throw Error(tile.manifest_path.string(),
                  std::string("names no ") + map + " file under \"files\"");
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

/// How one map is stored, read from the first tile's file; every tile's file must agree.
struct MapLayout {
  std::string file_name;
  detail::ImageFileFormat format;
  int channels = 0;
};

std::string format_name_of(const fs::path& file) {
  return file.extension() == ".exr" ? "openexr" : "png";
}

MapLayout check_map_files(const std::vector<Tile>& tiles, const char* map) {
  MapLayout layout;
  layout.file_name = tiles.front().manifest["files"][map].get<std::string>();
  const nlohmann::json& spaces = tiles.front().manifest["color_spaces"];
  const bool srgb = spaces.is_object() && spaces.value(map, "") == "sRGB";
  for (const Tile& tile : tiles) {
    const fs::path path = tile.folder / layout.file_name;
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
    if (&tile == &tiles.front()) {
      layout.format = {format_name_of(path), spec.format, srgb ? "sRGB" : "Linear"};
      layout.channels = spec.nchannels;
    } else if (spec.nchannels != layout.channels || spec.format != layout.format.pixel_type) {
      throw Error(path.string(), "is stored unlike the first tile's " + layout.file_name +
                                     " (channels or pixel type differ)");
    }
  }
  return layout;
}

/// Streams one map from the tiles into `temporary`, row by row.
void stitch_map(const std::vector<Tile>& tiles, const MapLayout& layout, int size,
                const fs::path& temporary, const fs::path& reported) {
  auto output = OIIO::ImageOutput::create(layout.format.format_name);
  if (!output)
    throw Error(reported.string(), "OpenImageIO cannot write " + layout.format.format_name);
  OIIO::ImageSpec spec(size, size, layout.channels, layout.format.pixel_type);
  detail::apply_file_attributes(spec, layout.format);
  if (!output->open(temporary.string(), spec)) {
    throw Error(reported.string(), "cannot create: " + output->geterror());
  }
  const std::size_t pixel_bytes = spec.pixel_bytes();
  std::vector<std::byte> row(pixel_bytes * static_cast<std::size_t>(size));
  std::vector<std::size_t> order(tiles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return tiles[a].region.y < tiles[b].region.y; });
  std::vector<std::pair<std::size_t, std::unique_ptr<OIIO::ImageInput>>> open;
  std::size_t next = 0;
  for (int y = 0; y < size; ++y) {
    std::erase_if(open, [&](const auto& entry) {
      const PixelRegion& r = tiles[entry.first].region;
      return y >= r.y + r.height;
    });
    for (; next < order.size() && tiles[order[next]].region.y == y; ++next) {
      const fs::path path = tiles[order[next]].folder / layout.file_name;
      auto input = OIIO::ImageInput::open(path.string());
      if (!input) throw Error(path.string(), "cannot be read: " + OIIO::geterror());
      open.emplace_back(order[next], std::move(input));
    }
    for (auto& [index, input] : open) {
      const PixelRegion& r = tiles[index].region;
      if (!input->read_scanline(y - r.y, 0, layout.format.pixel_type,
                                row.data() + pixel_bytes * static_cast<std::size_t>(r.x))) {
        throw Error((tiles[index].folder / layout.file_name).string(),
                    "cannot be read: " + input->geterror());
      }
    }
    if (!output->write_scanline(y, 0, layout.format.pixel_type, row.data())) {
      throw Error(reported.string(), "cannot write: " + output->geterror());
    }
  }
  if (!output->close()) throw Error(reported.string(), "cannot finish: " + output->geterror());
}

}  // namespace

StitchedSet stitch_texture_set(const fs::path& tiles_folder, const fs::path& output_folder,
                               const nlohmann::json& manifest_additions) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Tile> tiles = read_tiles(tiles_folder);
  check_same_image(tiles);
  const int size = tiles.front().manifest["size"].get<int>();
  check_coverage(tiles, size);
  std::vector<MapLayout> layouts;
  for (const char* map : kMaps) layouts.push_back(check_map_files(tiles, map));

  StitchedSet result;
  result.name = tiles.front().manifest_path.stem().string();
  result.size = size;
  result.tiles = static_cast<int>(tiles.size());
  check_texture_set_name(result.name);
  prepare_output_folder(output_folder);
  StagedFiles staged(output_folder);
  std::vector<fs::path> temporaries;
  for (const MapLayout& layout : layouts) temporaries.push_back(staged.stage(layout.file_name));
  std::vector<std::size_t> maps = {0, 1, 2, 3};
  tbb::parallel_for_each(maps.begin(), maps.end(), [&](std::size_t i) {
    stitch_map(tiles, layouts[i], size, temporaries[i], staged.final_path(layouts[i].file_name));
  });

  nlohmann::json manifest = tiles.front().manifest;
  manifest["region"] = {{"x", 0}, {"y", 0}, {"width", size}, {"height", size}};
  manifest["stitched_from"] = {{"tiles", result.tiles}, {"folder", tiles_folder.string()}};
  manifest["timings_ms"] = {
      {"stitch", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count()}};
  manifest.erase("command_line");
  if (manifest_additions.is_object()) manifest.update(manifest_additions);
  const std::string manifest_name = result.name + ".json";
  detail::write_text_file(
      manifest.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
      staged.stage(manifest_name, StagedRole::marker), staged.final_path(manifest_name));
  staged.commit();
  result.manifest_path = output_folder / manifest_name;
  return result;
}

}  // namespace texgen::core
