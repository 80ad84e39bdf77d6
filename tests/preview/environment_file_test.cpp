// Environment map files (`preview --env`): 8-bit files are decoded from sRGB, float files
// taken as they are, and files that are missing or not RGB are refused naming the file.

#include "texgen/surfaces/preview/environment_file.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "texgen/core/error.hpp"

namespace texgen::surfaces {
namespace {

namespace fs = std::filesystem;

/// A 2x1 image of `channels` channels, every value `value`, written as `name` in a fresh
/// scratch folder in the stored format `format`.
fs::path write_image(const std::string& name, int channels, float value, OIIO::TypeDesc format) {
  const fs::path folder =
      fs::temp_directory_path() / ("texgen-env-test-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  OIIO::ImageBuf image(OIIO::ImageSpec(2, 1, channels, OIIO::TypeDesc::FLOAT));
  const float values[4] = {value, value, value, value};
  for (int x = 0; x < 2; ++x) image.setpixel(x, 0, values);
  image.set_write_format(format);
  const fs::path path = folder / name;
  EXPECT_TRUE(image.write(path.string())) << image.geterror();
  return path;
}

std::string load_error(const fs::path& path) {
  try {
    (void)load_environment(path.string());
  } catch (const core::Error& error) {
    return error.what();
  }
  return "";
}

TEST(EnvironmentFile, EightBitFilesAreDecodedFromSrgbAndFloatFilesAreLinear) {
  const OIIO::ImageBuf srgb =
      load_environment(write_image("srgb.png", 4, 0.5f, OIIO::TypeDesc::UINT8).string());
  ASSERT_EQ(srgb.nchannels(), 3);  // alpha dropped
  float texel[3];
  srgb.getpixel(1, 0, texel);
  EXPECT_NEAR(texel[0], 0.2158f, 2e-3f);  // sRGB 128/255
  const OIIO::ImageBuf linear =
      load_environment(write_image("linear.exr", 3, 0.5f, OIIO::TypeDesc::FLOAT).string());
  linear.getpixel(0, 0, texel);
  EXPECT_EQ(texel[2], 0.5f);
}

TEST(EnvironmentFile, MissingOrSingleChannelFilesAreRefusedNamingTheFile) {
  const fs::path grey = write_image("grey.png", 1, 0.5f, OIIO::TypeDesc::UINT8);
  EXPECT_NE(load_error(grey).find("grey.png"), std::string::npos);
  EXPECT_NE(load_error(grey).find("RGB"), std::string::npos);
  const fs::path missing = grey.parent_path() / "missing.exr";
  EXPECT_NE(load_error(missing).find("missing.exr"), std::string::npos);
  fs::remove_all(grey.parent_path());
}

}  // namespace
}  // namespace texgen::surfaces
