// read_texture_set: a written set reads back to the same maps (within the file encodings'
// steps), and every kind of broken set is refused naming the file.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/texture_set_reader.hpp"
#include "texgen/core/tile_domain.hpp"

namespace texgen::core {
namespace {

using testing::TemporaryFolder;

std::vector<float> values(const OIIO::ImageBuf& image) {
  std::vector<float> out(image.roi().npixels() * static_cast<std::size_t>(image.nchannels()));
  image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

float largest_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  const std::vector<float> x = values(a), y = values(b);
  EXPECT_EQ(x.size(), y.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    worst = std::max(worst, std::abs(x[i] - y[i]));
  return worst;
}

TextureSet wave_set(const std::string& name) {
  TextureSet set = bake_tile(testing::WaveField(0.25, 0.5), {.size = 32}, 1, Progress::silent());
  set.name = name;
  return set;
}

std::string error_of(const std::filesystem::path& location, const std::string& name = "") {
  try {
    read_texture_set(location, name);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

void write_json(const std::filesystem::path& path, const nlohmann::json& json) {
  std::ofstream(path) << json.dump(2);
}

TEST(TextureSetReader, ReadsBackWhatTheWriterWrote) {
  TemporaryFolder folder;
  const TextureSet written = wave_set("wave");
  write_texture_set(written, folder.path());
  const TextureSet read = read_texture_set(folder.path());
  EXPECT_EQ(read.name, "wave");
  EXPECT_EQ(read.manifest["generator"], "test:wave");
  EXPECT_FLOAT_EQ(read.height_amplitude, written.height_amplitude);
  ASSERT_EQ(read.basecolor.nchannels(), 3);
  ASSERT_EQ(read.height.nchannels(), 1);
  ASSERT_EQ(read.normal.nchannels(), 3);
  // 8-bit sRGB: half a step (0.5/255) is at most 1.14/255 in linear (slope 2.27 at white).
  EXPECT_LT(largest_difference(read.basecolor, written.basecolor), 1.15f / 255.0f);
  // 16-bit height over [-a, a]: half a step is a / 65535.
  EXPECT_LT(largest_difference(read.height, written.height),
            1.01f * written.height_amplitude / 65535.0f);
  // 8-bit normals, renormalised.
  EXPECT_LT(largest_difference(read.normal, written.normal), 2.0f / 255.0f);
}

TEST(TextureSetReader, AManifestPathOrANameSelectsTheSet) {
  TemporaryFolder folder;
  write_texture_set(wave_set("a"), folder.path());
  write_texture_set(wave_set("b"), folder.path());
  const std::string message = error_of(folder.path());
  EXPECT_NE(message.find("several"), std::string::npos) << message;
  EXPECT_NE(message.find("a, b"), std::string::npos) << message;
  EXPECT_EQ(read_texture_set(folder.path(), "b").name, "b");
  EXPECT_EQ(read_texture_set(folder.path() / "a.json").name, "a");
  EXPECT_NE(error_of(folder.path(), "c").find("no texture set named 'c'"), std::string::npos);
}

TEST(TextureSetReader, MissingFolderOrManifestIsRefused) {
  TemporaryFolder folder;
  EXPECT_NE(error_of(folder.path() / "nowhere").find("no such"), std::string::npos);
  EXPECT_NE(error_of(folder.path()).find("no texture set manifest"), std::string::npos);
  std::ofstream(folder.path() / "broken.json") << "{ not json";
  EXPECT_NE(error_of(folder.path() / "broken.json").find("not valid JSON"), std::string::npos);
}

TEST(TextureSetReader, MissingMapFileIsRefusedNamingIt) {
  TemporaryFolder folder;
  write_texture_set(wave_set("wave"), folder.path());
  std::filesystem::remove(folder.path() / "wave_normal.png");
  const std::string message = error_of(folder.path());
  EXPECT_NE(message.find("wave_normal.png"), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(TextureSetReader, ManifestWithoutAMapEntryIsRefused) {
  TemporaryFolder folder;
  write_texture_set(wave_set("wave"), folder.path());
  nlohmann::json manifest = nlohmann::json::parse(std::ifstream(folder.path() / "wave.json"));
  manifest["files"].erase("height");
  write_json(folder.path() / "wave.json", manifest);
  EXPECT_NE(error_of(folder.path() / "wave.json").find("\"height\""), std::string::npos);
}

TEST(TextureSetReader, MapNamesOutsideTheManifestsFolderAreRefusedNamingThem) {
  TemporaryFolder folder;
  std::filesystem::create_directories(folder.path() / "set");
  write_texture_set(wave_set("wave"), folder.path() / "set");
  std::filesystem::copy_file(folder.path() / "set" / "wave_height.png", folder.path() / "x.png");
  const nlohmann::json original =
      nlohmann::json::parse(std::ifstream(folder.path() / "set" / "wave.json"));
  for (const std::string name : {"../x.png", "/etc/passwd", "maps/../../x.png"}) {
    nlohmann::json manifest = original;
    manifest["files"]["height"] = name;
    write_json(folder.path() / "set" / "wave.json", manifest);
    const std::string message = error_of(folder.path() / "set");
    EXPECT_NE(message.find("'" + name + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("outside"), std::string::npos) << message;
  }
}

TEST(TextureSetReader, WrongChannelCountsAreRefused) {
  TemporaryFolder folder;
  write_texture_set(wave_set("wave"), folder.path());
  // An RGB image where the height map should be.
  std::filesystem::copy_file(folder.path() / "wave_basecolor.png",
                             folder.path() / "wave_height.png",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string message = error_of(folder.path());
  EXPECT_NE(message.find("3 channels, expected 1"), std::string::npos) << message;
}

TEST(TextureSetReader, MapsOfDifferentSizesAreRefused) {
  TemporaryFolder folder;
  write_texture_set(wave_set("wave"), folder.path());
  TemporaryFolder other;
  TextureSet small = bake_tile(testing::WaveField(0.25, 0.5), {.size = 16}, 1, Progress::silent());
  small.name = "wave";
  write_texture_set(small, other.path());
  std::filesystem::copy_file(other.path() / "wave_normal.png", folder.path() / "wave_normal.png",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string message = error_of(folder.path());
  EXPECT_NE(message.find("16x16"), std::string::npos) << message;
  EXPECT_NE(message.find("same size"), std::string::npos) << message;
}

TEST(TextureSetReader, HeightUsesTheManifestScale) {
  TemporaryFolder folder;
  write_texture_set(wave_set("wave"), folder.path());
  const TextureSet original = read_texture_set(folder.path());
  nlohmann::json manifest = nlohmann::json::parse(std::ifstream(folder.path() / "wave.json"));
  manifest["height_encoding"]["scale"] = 2.0 * manifest["height_encoding"]["scale"].get<double>();
  write_json(folder.path() / "wave.json", manifest);
  const TextureSet doubled = read_texture_set(folder.path());
  const std::vector<float> a = values(original.height), b = values(doubled.height);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], 2.0f * a[i], 1e-6f);
}

}  // namespace
}  // namespace texgen::core
