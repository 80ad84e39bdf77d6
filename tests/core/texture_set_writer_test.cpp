// write_texture_set: file formats, encodings, manifest additions, atomic failure.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/tile_domain.hpp"

namespace texgen::core {
namespace {

using testing::TemporaryFolder;

/// A width x 1 texture set whose pixel i holds colour `colors[i]` (grey), height
/// `heights[i]` and normal `normals[i]`.
TextureSet row_set(const std::vector<float>& colors, const std::vector<float>& heights,
                   const std::vector<glm::vec3>& normals, float amplitude) {
  const int width = static_cast<int>(colors.size());
  TextureSet set;
  set.name = "row";
  set.height_amplitude = amplitude;
  set.basecolor.reset(OIIO::ImageSpec(width, 1, 3, OIIO::TypeDesc::FLOAT));
  set.height.reset(OIIO::ImageSpec(width, 1, 1, OIIO::TypeDesc::FLOAT));
  set.normal.reset(OIIO::ImageSpec(width, 1, 3, OIIO::TypeDesc::FLOAT));
  for (int i = 0; i < width; ++i) {
    const auto at = static_cast<std::size_t>(i);
    const float grey[3] = {colors[at], colors[at], colors[at]};
    set.basecolor.setpixel(i, 0, grey);
    set.height.setpixel(i, 0, &heights[at]);
    set.normal.setpixel(i, 0, &normals[at].x);
  }
  return set;
}

TextureSet small_set() {
  TextureSet set = bake_tile(testing::WaveField(0.25, 0.5), {.size = 16}, 1, Progress::silent());
  set.name = "wave";
  set.manifest["custom"] = "kept";
  return set;
}

struct FileImage {
  std::string format;
  OIIO::ImageSpec spec;
  std::vector<float> values;  ///< normalised to [0,1] for integer formats
};

FileImage read_image(const std::filesystem::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) {
    ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
    return {};
  }
  FileImage image{input->format_name(), input->spec(), {}};
  image.values.resize(image.spec.image_pixels() * static_cast<std::size_t>(image.spec.nchannels));
  EXPECT_TRUE(
      input->read_image(0, 0, 0, image.spec.nchannels, OIIO::TypeDesc::FLOAT, image.values.data()));
  return image;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

TEST(WriteTextureSet, WritesFiveFilesWithTheDocumentedFormats) {
  TemporaryFolder folder;
  write_texture_set(small_set(), folder.path());
  EXPECT_EQ(folder.entries(),
            (std::vector<std::string>{"wave.json", "wave_basecolor.png", "wave_displacement.exr",
                                      "wave_height.png", "wave_normal.png"}));

  const FileImage basecolor = read_image(folder.path() / "wave_basecolor.png");
  EXPECT_EQ(basecolor.format, "png");
  EXPECT_EQ(basecolor.spec.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(basecolor.spec.nchannels, 3);
  EXPECT_EQ(basecolor.spec.get_string_attribute("oiio:ColorSpace"), "sRGB");

  const FileImage height = read_image(folder.path() / "wave_height.png");
  EXPECT_EQ(height.format, "png");
  EXPECT_EQ(height.spec.format, OIIO::TypeDesc::UINT16);
  EXPECT_EQ(height.spec.nchannels, 1);

  const FileImage normal = read_image(folder.path() / "wave_normal.png");
  EXPECT_EQ(normal.format, "png");
  EXPECT_EQ(normal.spec.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(normal.spec.nchannels, 3);

  const FileImage displacement = read_image(folder.path() / "wave_displacement.exr");
  EXPECT_EQ(displacement.format, "openexr");
  EXPECT_EQ(displacement.spec.format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(displacement.spec.nchannels, 1);

  for (const FileImage* image : {&basecolor, &height, &normal, &displacement}) {
    EXPECT_EQ(image->spec.width, 16);
    EXPECT_EQ(image->spec.height, 16);
  }
}

TEST(WriteTextureSet, DisplacementHoldsTheHeightsInObjectUnitsExactly) {
  TemporaryFolder folder;
  const TextureSet set = small_set();
  write_texture_set(set, folder.path());
  const FileImage displacement = read_image(folder.path() / "wave_displacement.exr");
  std::vector<float> heights(256);
  ASSERT_TRUE(set.height.get_pixels(set.height.roi(), OIIO::TypeDesc::FLOAT, heights.data()));
  EXPECT_EQ(displacement.values, heights);
}

TEST(WriteTextureSet, HeightPngStoresMidLevelPlusHeightOverTwiceTheAmplitude) {
  TemporaryFolder folder;
  const float amplitude = 0.5f;
  const std::vector<float> heights{-0.5f, -0.25f, 0.0f, 0.1f, 0.5f, 0.9f, -2.0f};
  const std::vector<float> expected{0.0f, 0.25f, 0.5f, 0.6f, 1.0f, 1.0f, 0.0f};  // clamped
  write_texture_set(row_set(std::vector<float>(7, 0.0f), heights,
                            std::vector<glm::vec3>(7, glm::vec3(0, 0, 1)), amplitude),
                    folder.path());
  const FileImage height = read_image(folder.path() / "row_height.png");
  ASSERT_EQ(height.values.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(height.values[i], expected[i], 0.5 / 65535.0 + 1e-7) << i;
  }
}

TEST(WriteTextureSet, NormalPngStoresHalfNormalPlusHalf) {
  TemporaryFolder folder;
  const std::vector<glm::vec3> normals{{0, 0, 1}, {-1, 0, 0}, {0.6f, -0.8f, 0}};
  write_texture_set(row_set(std::vector<float>(3, 0.0f), std::vector<float>(3, 0.0f), normals, 1),
                    folder.path());
  const FileImage normal = read_image(folder.path() / "row_normal.png");
  const std::vector<float> expected{0.5f, 0.5f, 1.0f, 0.0f, 0.5f, 0.5f, 0.8f, 0.1f, 0.5f};
  ASSERT_EQ(normal.values.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(normal.values[i], expected[i], 0.5 / 255.0 + 1e-6) << i;
  }
}

TEST(WriteTextureSet, BasecolorPngIsSrgbEncoded) {
  TemporaryFolder folder;
  const std::vector<float> linear{0.0f, 0.002f, 0.0031308f, 0.18f, 0.5f, 1.0f, 3.0f};
  write_texture_set(row_set(linear, std::vector<float>(7, 0.0f),
                            std::vector<glm::vec3>(7, glm::vec3(0, 0, 1)), 1),
                    folder.path());
  const FileImage basecolor = read_image(folder.path() / "row_basecolor.png");
  ASSERT_EQ(basecolor.values.size(), 3 * linear.size());
  for (std::size_t i = 0; i < linear.size(); ++i) {
    const double c = std::min(static_cast<double>(linear[i]), 1.0);
    const double srgb = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    EXPECT_NEAR(basecolor.values[3 * i], srgb, 0.5 / 255.0 + 1e-6) << linear[i];
  }
  EXPECT_NEAR(basecolor.values[3 * 4], 188.0 / 255.0, 1e-6);  // linear 0.5 -> sRGB 0.7354
}

TEST(WriteTextureSet, FilesCarryNoTimestampSoTheSameSetGivesTheSameBytes) {
  TemporaryFolder folder;
  write_texture_set(small_set(), folder.path());
  for (const char* file :
       {"wave_basecolor.png", "wave_height.png", "wave_normal.png", "wave_displacement.exr"}) {
    EXPECT_EQ(read_image(folder.path() / file).spec.find_attribute("DateTime"), nullptr) << file;
  }
}

TEST(WriteTextureSet, ManifestGivesTheAmplitudeInItsShortestDecimalForm) {
  TemporaryFolder folder;
  write_texture_set(row_set({0.0f}, {0.0f}, {{0, 0, 1}}, 0.002f), folder.path());
  const nlohmann::json encoding = read_json(folder.path() / "row.json").at("height_encoding");
  EXPECT_EQ(encoding.at("amplitude"), 0.002);
  EXPECT_EQ(encoding.at("scale"), 0.004);
}

TEST(WriteTextureSet, ZeroAmplitudeWritesTheMidLevel) {
  TemporaryFolder folder;
  write_texture_set(row_set({0.0f, 0.0f}, {0.0f, 0.0f}, {{0, 0, 1}, {0, 0, 1}}, 0.0f),
                    folder.path());
  const FileImage height = read_image(folder.path() / "row_height.png");
  EXPECT_NEAR(height.values.at(0), 0.5f, 1e-4);
  EXPECT_EQ(read_json(folder.path() / "row.json").at("height_encoding").at("scale"), 0.0);
}

TEST(WriteTextureSet, ManifestKeepsItsContentAndGainsFilesColourSpacesAndEncoding) {
  TemporaryFolder folder;
  write_texture_set(small_set(), folder.path());
  const nlohmann::json manifest = read_json(folder.path() / "wave.json");
  EXPECT_EQ(manifest.at("custom"), "kept");
  EXPECT_EQ(manifest.at("generator"), "test:wave");
  EXPECT_EQ(manifest.at("files").at("basecolor"), "wave_basecolor.png");
  EXPECT_EQ(manifest.at("files").at("height"), "wave_height.png");
  EXPECT_EQ(manifest.at("files").at("normal"), "wave_normal.png");
  EXPECT_EQ(manifest.at("files").at("displacement"), "wave_displacement.exr");
  EXPECT_EQ(manifest.at("color_spaces").at("basecolor"), "sRGB");
  EXPECT_EQ(manifest.at("color_spaces").at("height"), "linear");
  EXPECT_EQ(manifest.at("color_spaces").at("normal"), "linear");
  EXPECT_EQ(manifest.at("color_spaces").at("displacement"), "linear");
  const nlohmann::json& encoding = manifest.at("height_encoding");
  EXPECT_EQ(encoding.at("mid_level"), 0.5);
  EXPECT_EQ(encoding.at("scale"), 0.5);
  EXPECT_EQ(encoding.at("amplitude"), 0.25);
  EXPECT_EQ(encoding.at("unit"), "object units");
  EXPECT_EQ(manifest.at("normal_convention"), "OpenGL (+X right, +Y up), tangent space");
  EXPECT_TRUE(manifest.at("timings_ms").at("write_maps").is_number());
  EXPECT_TRUE(manifest.at("timings_ms").at("bake").is_number()) << "the bake's timing is kept";
}

TEST(WriteTextureSet, CreatesAMissingOutputFolder) {
  TemporaryFolder folder;
  write_texture_set(small_set(), folder.path() / "a" / "b");
  EXPECT_TRUE(std::filesystem::exists(folder.path() / "a" / "b" / "wave_normal.png"));
}

TEST(WriteTextureSet, OverwritesAnEarlierSet) {
  TemporaryFolder folder;
  write_texture_set(small_set(), folder.path());
  write_texture_set(small_set(), folder.path());
  EXPECT_EQ(folder.entries().size(), 5u);
}

TEST(WriteTextureSet, FolderUnderARegularFileThrowsAndWritesNothing) {
  TemporaryFolder folder;
  std::ofstream(folder.path() / "somefile") << "not a folder";
  try {
    write_texture_set(small_set(), folder.path() / "somefile" / "sub");
    FAIL() << "expected core::Error";
  } catch (const Error& error) {
    EXPECT_NE(error.subject().find("somefile"), std::string::npos) << error.what();
  }
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"somefile"});
}

TEST(WriteTextureSet, FailureAfterSomeFilesWereWrittenLeavesNoFileBehind) {
  TemporaryFolder folder;
  // A folder where the normal map should go: every map is written, the renames cannot be.
  std::filesystem::create_directory(folder.path() / "wave_normal.png");
  try {
    write_texture_set(small_set(), folder.path());
    FAIL() << "expected core::Error";
  } catch (const Error& error) {
    EXPECT_NE(error.subject().find("wave_normal.png"), std::string::npos) << error.what();
  }
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"wave_normal.png"});
}

TEST(WriteTextureSet, RejectsNamesThatAreNotPlainFileNames) {
  TemporaryFolder folder;
  for (const char* name : {"", ".", "..", "a/b", "a\\b"}) {
    TextureSet set = small_set();
    set.name = name;
    EXPECT_THROW(write_texture_set(set, folder.path() / "out"), Error) << name;
  }
  EXPECT_TRUE(folder.entries().empty());
}

TEST(WriteTextureSet, RejectsMapsWithWrongChannelsOrSizes) {
  TemporaryFolder folder;
  TextureSet wrong_channels = small_set();
  wrong_channels.height.reset(OIIO::ImageSpec(16, 16, 3, OIIO::TypeDesc::FLOAT));
  EXPECT_THROW(write_texture_set(wrong_channels, folder.path()), Error);
  TextureSet wrong_size = small_set();
  wrong_size.normal.reset(OIIO::ImageSpec(8, 16, 3, OIIO::TypeDesc::FLOAT));
  EXPECT_THROW(write_texture_set(wrong_size, folder.path()), Error);
  TextureSet empty = small_set();
  empty.basecolor.clear();
  EXPECT_THROW(write_texture_set(empty, folder.path()), Error);
  TextureSet negative = small_set();
  negative.height_amplitude = -1.0f;
  EXPECT_THROW(write_texture_set(negative, folder.path()), Error);
  EXPECT_TRUE(folder.entries().empty());
}

}  // namespace
}  // namespace texgen::core
