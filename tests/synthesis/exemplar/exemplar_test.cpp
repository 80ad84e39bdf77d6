#include "texgen/synthesis/exemplar/exemplar.hpp"

#include <filesystem>
#include <fstream>

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include "texgen/core/error.hpp"

namespace texgen::synthesis {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "texgen_exemplar_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

void write_constant(const std::filesystem::path& path, int w, int h, int channels, float value) {
  OIIO::ImageBuf image(OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::UINT8));
  std::vector<float> v(static_cast<size_t>(channels), value);
  OIIO::ImageBufAlgo::fill(image, v);
  ASSERT_TRUE(image.write(path.string()));
}

TEST(Exemplar, GreyImageIsSpreadOverThreeChannels) {
  const auto path = scratch("grey.png");
  write_constant(path, 8, 6, 1, 0.4f);
  const Exemplar exemplar = load_exemplar({path, {}, {}});
  EXPECT_EQ(exemplar.width(), 8);
  EXPECT_EQ(exemplar.height_px(), 6);
  ASSERT_EQ(exemplar.color.spec().nchannels, 3);
  float rgb[3];
  exemplar.color.getpixel(3, 2, rgb, 3);
  EXPECT_NEAR(rgb[0], 102.0f / 255.0f, 1e-6f);  // 0.4 quantised to 8 bits
  EXPECT_EQ(rgb[0], rgb[1]);
  EXPECT_EQ(rgb[0], rgb[2]);
  EXPECT_FALSE(exemplar.has_height());
  EXPECT_EQ(exemplar.name, "grey");
}

TEST(Exemplar, CompanionMapOfAnotherSizeIsRefusedWithBothSizes) {
  const auto color = scratch("color.png"), height = scratch("height.png");
  write_constant(color, 8, 8, 3, 0.5f);
  write_constant(height, 8, 4, 1, 0.5f);
  try {
    load_exemplar({color, height, {}});
    FAIL() << "a 8x4 height map beside an 8x8 exemplar was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("8x4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("8x8"), std::string::npos) << e.what();
  }
}

TEST(Exemplar, NormalMapIsDecodedToUnitVectors) {
  const auto color = scratch("c.png"), normal = scratch("n.png");
  write_constant(color, 4, 4, 3, 0.5f);
  write_constant(normal, 4, 4, 3, 0.5f);  // (0.5,0.5,0.5) decodes to a zero vector
  OIIO::ImageBuf flat(OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::UINT8));
  OIIO::ImageBufAlgo::fill(flat, {0.5f, 0.5f, 1.0f});
  ASSERT_TRUE(flat.write(normal.string()));
  const Exemplar exemplar = load_exemplar({color, {}, normal});
  ASSERT_TRUE(exemplar.has_normal());
  float n[3];
  exemplar.normal.getpixel(1, 1, n, 3);
  EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0f, 1e-5f);
  EXPECT_GT(n[2], 0.99f);
}

TEST(Exemplar, UnreadableFileIsRefusedNamingIt) {
  const auto path = scratch("not-an-image.png");
  { std::ofstream(path) << "hello"; }
  try {
    load_exemplar({path, {}, {}});
    FAIL() << "a text file was read as an exemplar";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not-an-image.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace texgen::synthesis
