// read_texture_set: the manifest, then each map it lists, checked and decoded.

#include "texgen/core/texture_set_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "texgen/core/contained_path.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"
#include "texgen/core/srgb.hpp"
#include "texture_set_manifest.hpp"

namespace texgen::core {

namespace {

namespace fs = std::filesystem;

std::string or_unknown(std::string message) {
  return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

bool looks_like_manifest(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  return json.is_object() && json.contains("files") && json["files"].is_object();
}

/// A map file as read: float values, `channels` per pixel.
struct MapPixels {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> values;
};

/// `text` with control characters shown as '?', so a message stays on one line.
std::string printable(std::string text) {
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return text;
}

fs::path map_path(const nlohmann::json& manifest, const fs::path& manifest_path,
                  const char* which) {
  const nlohmann::json& files = manifest["files"];
  if (!files.contains(which) || !files[which].is_string()) {
    throw Error(manifest_path.string(),
                std::string("the manifest's \"files\" has no \"") + which + "\" file name");
  }
  const std::string file_name = files[which].get<std::string>();
  if (!stays_inside_folder(file_name)) {
    throw Error(manifest_path.string(), std::string("the ") + which + " map '" +
                                            printable(file_name) +
                                            "' is outside the manifest's folder; a set's maps "
                                            "must be files beside its manifest");
  }
  const fs::path path = manifest_path.parent_path() / file_name;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw Error(path.string(), std::string("the ") + which + " map listed in " +
                                   manifest_path.filename().string() + " does not exist");
  }
  return path;
}

// The conversion buffer OpenImageIO's read_image allocates (1 << 26 bytes).
constexpr std::size_t kConversionBufferBytes = std::size_t{1} << 26;

std::unique_ptr<OIIO::ImageInput> open_image(const fs::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) {
    throw Error(path.string(), "cannot read the image: " + or_unknown(OIIO::geterror()));
  }
  return input;
}

void check_channels(const fs::path& path, const char* which, int channels, int min_channels,
                    int max_channels) {
  if (channels < min_channels || channels > max_channels) {
    const std::string expected =
        min_channels == max_channels
            ? std::to_string(min_channels)
            : std::to_string(min_channels) + " or " + std::to_string(max_channels);
    throw Error(path.string(), std::string("the ") + which + " map has " +
                                   std::to_string(channels) + " channels, expected " + expected);
  }
}

MapPixels read_map(const fs::path& path, const char* which, int min_channels, int max_channels) {
  auto input = open_image(path);
  const OIIO::ImageSpec& spec = input->spec();
  check_channels(path, which, spec.nchannels, min_channels, max_channels);
  if (spec.width <= 0 || spec.height <= 0) {
    throw Error(path.string(), std::string("the ") + which + " map is empty");
  }
  require_image_memory(path.string(), spec.width, spec.height, spec.depth, spec.nchannels);
  MapPixels map{spec.width, spec.height, spec.nchannels, {}};
  map.values.resize(static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height) *
                    static_cast<std::size_t>(map.channels));
  // Asked for floats, OpenImageIO converts through a buffer of 64 MiB whatever the image's
  // size (ASan makes that slow): a map smaller than that, of one pixel type for all its
  // channels, is decoded as stored (TypeUnknown) and converted here, so reading never takes
  // more memory than before.
  const OIIO::TypeDesc stored = spec.format;
  const std::size_t native_bytes = map.values.size() * stored.size();
  bool read = false;
  if (native_bytes <= kConversionBufferBytes && spec.channelformats.empty()) {
    std::vector<unsigned char> native(native_bytes);
    read = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeUnknown, native.data()) &&
           OIIO::convert_pixel_values(stored, native.data(), OIIO::TypeDesc::FLOAT,
                                      map.values.data(), static_cast<int>(map.values.size()));
  } else {
    read = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, map.values.data());
  }
  if (!read) {
    throw Error(path.string(), "cannot decode the image: " + or_unknown(input->geterror()));
  }
  return map;
}

float clamped_srgb_to_linear(float encoded) {
  return static_cast<float>(
      core::srgb_to_linear(std::clamp(static_cast<double>(encoded), 0.0, 1.0)));
}

/// A float ImageBuf of `channels` channels filled by `decode(values of one pixel, out)`.
template <typename Decode>
OIIO::ImageBuf decoded_image(const MapPixels& map, int channels, Decode decode) {
  OIIO::ImageBuf image(OIIO::ImageSpec(map.width, map.height, channels, OIIO::TypeDesc::FLOAT));
  std::vector<float> out(static_cast<std::size_t>(map.width) *
                         static_cast<std::size_t>(map.height) * static_cast<std::size_t>(channels));
  const std::size_t pixels =
      static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height);
  for (std::size_t i = 0; i < pixels; ++i) {
    decode(&map.values[i * static_cast<std::size_t>(map.channels)],
           &out[i * static_cast<std::size_t>(channels)]);
  }
  image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return image;
}

double number_or(const nlohmann::json& object, const char* key, double fallback,
                 const fs::path& manifest_path) {
  if (!object.is_object() || !object.contains(key)) {
    return fallback;
  }
  if (!object[key].is_number() || !std::isfinite(object[key].get<double>())) {
    throw Error(manifest_path.string(),
                std::string("\"height_encoding\".\"") + key + "\" must be a finite number");
  }
  return object[key].get<double>();
}

void check_same_size(const MapPixels& map, const MapPixels& reference, const fs::path& path,
                     const char* which) {
  if (map.width != reference.width || map.height != reference.height) {
    throw Error(path.string(), std::string("the ") + which + " map is " +
                                   std::to_string(map.width) + "x" + std::to_string(map.height) +
                                   " but the basecolor map is " + std::to_string(reference.width) +
                                   "x" + std::to_string(reference.height) +
                                   "; every map of a set must have the same size");
  }
}

}  // namespace

fs::path find_texture_set_manifest(const fs::path& location, const std::string& name) {
  std::error_code error;
  if (!fs::exists(location, error)) {
    throw Error(location.string(), "no such texture set folder or manifest");
  }
  if (fs::is_regular_file(location, error)) {
    if (location.extension() != ".json") {
      throw Error(location.string(), "is a file but not a texture set manifest (*.json)");
    }
    return location;
  }
  if (!name.empty()) {
    check_texture_set_name(name);
    const fs::path path = location / (name + ".json");
    if (!fs::is_regular_file(path, error)) {
      throw Error(location.string(), "holds no texture set named '" + name + "' (no " +
                                         path.filename().string() + ")");
    }
    return path;
  }
  std::vector<fs::path> manifests;
  for (const auto& entry : fs::directory_iterator(location, error)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json" &&
        entry.path().filename().string().front() != '.' && looks_like_manifest(entry.path())) {
      manifests.push_back(entry.path());
    }
  }
  if (error) {
    throw Error(location.string(), "cannot list the folder: " + error.message());
  }
  if (manifests.empty()) {
    throw Error(location.string(),
                "holds no texture set manifest (<name>.json with a \"files\" object)");
  }
  if (manifests.size() > 1) {
    std::sort(manifests.begin(), manifests.end());
    std::string names;
    for (const fs::path& path : manifests) {
      names += (names.empty() ? "" : ", ") + path.stem().string();
    }
    throw Error(location.string(), "holds several texture sets (" + names + "); pick one by name");
  }
  return manifests.front();
}

TextureSet read_texture_set(const fs::path& location, const std::string& name) {
  const fs::path manifest_path = find_texture_set_manifest(location, name);
  TextureSet set;
  set.manifest = detail::read_manifest_file(manifest_path);
  set.name = manifest_path.stem().string();
  const nlohmann::json& manifest = set.manifest;
  if (!manifest.contains("files") || !manifest["files"].is_object()) {
    throw Error(manifest_path.string(), "the manifest has no \"files\" object naming the maps");
  }

  const fs::path basecolor_path = map_path(manifest, manifest_path, "basecolor");
  const fs::path height_path = map_path(manifest, manifest_path, "height");
  const fs::path normal_path = map_path(manifest, manifest_path, "normal");
  const MapPixels basecolor = read_map(basecolor_path, "basecolor", 3, 4);
  const MapPixels height = read_map(height_path, "height", 1, 1);
  check_same_size(height, basecolor, height_path, "height");
  const MapPixels normal = read_map(normal_path, "normal", 3, 3);
  check_same_size(normal, basecolor, normal_path, "normal");
  if (manifest["files"].contains("displacement")) {
    const fs::path displacement_path = map_path(manifest, manifest_path, "displacement");
    const auto input = open_image(displacement_path);
    check_channels(displacement_path, "displacement", input->spec().nchannels, 1, 1);
    const MapPixels header{input->spec().width, input->spec().height, 1, {}};
    check_same_size(header, basecolor, displacement_path, "displacement");
  }

  const nlohmann::json color_spaces = manifest.value("color_spaces", nlohmann::json::object());
  const bool srgb =
      !(color_spaces.is_object() && color_spaces.contains("basecolor") &&
        color_spaces["basecolor"].is_string() &&
        (color_spaces["basecolor"] == "linear" || color_spaces["basecolor"] == "Linear"));
  set.basecolor = decoded_image(basecolor, 3, [srgb](const float* in, float* out) {
    for (int c = 0; c < 3; ++c) out[c] = srgb ? clamped_srgb_to_linear(in[c]) : in[c];
  });

  const nlohmann::json encoding = manifest.value("height_encoding", nlohmann::json::object());
  const double amplitude = number_or(encoding, "amplitude", 0.5, manifest_path);
  const double scale = number_or(encoding, "scale", 2.0 * amplitude, manifest_path);
  const double mid_level = number_or(encoding, "mid_level", 0.5, manifest_path);
  if (scale < 0.0) {
    throw Error(manifest_path.string(), "\"height_encoding\".\"scale\" must be >= 0");
  }
  set.height_amplitude =
      static_cast<float>(encoding.contains("amplitude") ? amplitude : scale / 2.0);
  set.height = decoded_image(height, 1, [&](const float* in, float* out) {
    out[0] = static_cast<float>((static_cast<double>(in[0]) - mid_level) * scale);
  });

  set.normal = decoded_image(normal, 3, [](const float* in, float* out) {
    const float x = in[0] * 2.0f - 1.0f;
    const float y = in[1] * 2.0f - 1.0f;
    const float z = in[2] * 2.0f - 1.0f;
    const float length = std::sqrt(x * x + y * y + z * z);
    if (!(length > 1e-6f)) {
      out[0] = 0.0f;
      out[1] = 0.0f;
      out[2] = 1.0f;
      return;
    }
    out[0] = x / length;
    out[1] = y / length;
    out[2] = z / length;
  });
  return set;
}

}  // namespace texgen::core
