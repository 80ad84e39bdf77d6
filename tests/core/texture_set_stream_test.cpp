// The band-by-band writer: the maps decode to the values the old whole-image writer stored
// (OIIO's conversion of the exact encodings) at every compression level and thread count,
// the bytes do not depend on the thread count, and baking straight into the files equals
// baking then writing.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/fmath.h>
#include <OpenImageIO/imageio.h>
#include <tbb/task_arena.h>

#include "map_encoding.hpp"
#include "test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/texture_set_stream.hpp"
#include "texgen/core/tile_domain.hpp"

namespace texgen::core {
namespace {

using testing::TemporaryFolder;

/// 2000 x 100 texels: four bands of 32 rows and one of 4, so band seams are covered.
constexpr int kSize = 2000;
const TileDomain kDomain{.size = kSize, .extent = 1.3, .region = {0, 0, kSize, 100}};

TextureSet wave_set() {
  TextureSet set = bake_tile(testing::WaveField(0.25, 0.11), kDomain, 2, Progress::silent());
  set.name = "wave";
  return set;
}

template <typename T>
std::vector<T> decode(const std::filesystem::path& path, OIIO::TypeDesc type) {
  auto input = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(input) << path << ": " << OIIO::geterror();
  if (!input) return {};
  const OIIO::ImageSpec& spec = input->spec();
  std::vector<T> values(spec.image_pixels() * static_cast<std::size_t>(spec.nchannels));
  EXPECT_TRUE(input->read_image(0, 0, 0, spec.nchannels, type, values.data()));
  return values;
}

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

const float* floats(const OIIO::ImageBuf& image) {
  return static_cast<const float*>(image.localpixels());
}

/// The values the writer stored before banding: OIIO's conversion of the exact encodings.
void expect_old_values(const TextureSet& set, const std::filesystem::path& dir) {
  const std::size_t texels = static_cast<std::size_t>(kSize) * 100;
  const auto color = decode<std::uint8_t>(dir / "wave_basecolor.png", OIIO::TypeDesc::UINT8);
  const auto height = decode<std::uint16_t>(dir / "wave_height.png", OIIO::TypeDesc::UINT16);
  const auto normal = decode<std::uint8_t>(dir / "wave_normal.png", OIIO::TypeDesc::UINT8);
  const auto displacement = decode<float>(dir / "wave_displacement.exr", OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(color.size(), 3 * texels);
  ASSERT_EQ(height.size(), texels);
  ASSERT_EQ(normal.size(), 3 * texels);
  ASSERT_EQ(displacement.size(), texels);
  for (std::size_t i = 0; i < 3 * texels; ++i) {
    ASSERT_EQ(
        color[i],
        (OIIO::convert_type<float, std::uint8_t>(detail::linear_to_srgb(floats(set.basecolor)[i]))))
        << "basecolor value " << i;
    ASSERT_EQ(normal[i], (OIIO::convert_type<float, std::uint8_t>(
                             detail::encode_normal_component(floats(set.normal)[i]))))
        << "normal value " << i;
  }
  for (std::size_t i = 0; i < texels; ++i) {
    ASSERT_EQ(height[i], (OIIO::convert_type<float, std::uint16_t>(
                             detail::encode_height(floats(set.height)[i], set.height_amplitude))))
        << "height texel " << i;
    ASSERT_EQ(displacement[i], floats(set.height)[i]) << "displacement texel " << i;
  }
}

TEST(TextureSetStream, DecodesToTheOldValuesAtEveryLevelAndThreadCount) {
  const TextureSet set = wave_set();
  for (const int level : {0, 1, 2, 3, 4, 6, 9}) {
    std::string one_thread;
    for (const int threads : {1, 2}) {
      TemporaryFolder folder;
      TextureSetWriteOptions options;
      options.png_compression = level;
      tbb::task_arena arena(threads);
      arena.execute([&] { write_texture_set(set, folder.path(), options); });
      expect_old_values(set, folder.path());
      const std::string bytes = bytes_of(folder.path() / "wave_basecolor.png") +
                                bytes_of(folder.path() / "wave_height.png") +
                                bytes_of(folder.path() / "wave_normal.png");
      if (threads == 1) {
        one_thread = bytes;
      } else {
        EXPECT_EQ(bytes, one_thread) << "level " << level << ": bytes depend on threads";
      }
    }
  }
}

TEST(TextureSetStream, EveryExrCompressionKeepsTheFloats) {
  const TextureSet set = wave_set();
  std::vector<std::uintmax_t> sizes;
  for (const char* compression : {"none", "rle", "zips", "zip", "piz"}) {
    TemporaryFolder folder;
    TextureSetWriteOptions options;
    options.exr_compression = compression;
    write_texture_set(set, folder.path(), options);
    expect_old_values(set, folder.path());
    auto input = OIIO::ImageInput::open((folder.path() / "wave_displacement.exr").string());
    ASSERT_TRUE(input);
    EXPECT_EQ(input->spec().get_string_attribute("compression"), compression);
    sizes.push_back(std::filesystem::file_size(folder.path() / "wave_displacement.exr"));
  }
  EXPECT_LT(sizes[3], sizes[0]) << "zip compresses the smooth wave";
}

TEST(TextureSetStream, HigherLevelsAreSmaller) {
  const TextureSet set = wave_set();
  std::vector<std::uintmax_t> sizes;
  for (const int level : {0, 1, 9}) {
    TemporaryFolder folder;
    TextureSetWriteOptions options;
    options.png_compression = level;
    write_texture_set(set, folder.path(), options);
    sizes.push_back(std::filesystem::file_size(folder.path() / "wave_basecolor.png"));
  }
  EXPECT_GT(sizes[0], sizes[1]);
  EXPECT_GT(sizes[1], sizes[2]);
}

TEST(TextureSetStream, BakingIntoTheFilesEqualsBakingThenWriting) {
  const testing::WaveField field(0.25, 0.11);
  for (const TileDomain& domain :
       {kDomain, TileDomain{.size = 300, .extent = 2.0, .region = {17, 5, 211, 190}}}) {
    TemporaryFolder whole;
    TextureSet set = bake_tile(field, domain, 1, Progress::silent());
    set.name = "wave";
    write_texture_set(set, whole.path());
    for (const int threads : {1, 2}) {
      TemporaryFolder streamed;
      StagedFiles staged(streamed.path());
      const int width = domain.region.width, height = domain.region.height;
      TextureSetStream stream(staged, "wave", width, height, field.height_amplitude(), {});
      const nlohmann::json manifest =
          bake_tile_into(field, domain, threads, Progress::silent(), stream);
      EXPECT_TRUE(manifest.at("timings_ms").at("bake_and_write").is_number());
      const nlohmann::json written = stream.finish(manifest);
      staged.commit();
      for (const char* file :
           {"wave_basecolor.png", "wave_height.png", "wave_normal.png", "wave_displacement.exr"}) {
        EXPECT_EQ(bytes_of(streamed.path() / file), bytes_of(whole.path() / file))
            << file << " at " << threads << " threads";
      }
      EXPECT_EQ(written.at("file_bytes").at("basecolor").get<std::uintmax_t>(),
                std::filesystem::file_size(streamed.path() / "wave_basecolor.png"));
      EXPECT_EQ(written.at("compression").at("png_level"), 2);
      EXPECT_EQ(written.at("compression").at("exr"), "none");
    }
  }
}

TEST(TextureSetStream, RefusesBadOptionsNamingThem) {
  const auto message = [](const TextureSetWriteOptions& options) {
    try {
      check_write_options(options);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  TextureSetWriteOptions options;
  options.png_compression = 10;
  EXPECT_NE(message(options).find("--png-compression 10"), std::string::npos) << message(options);
  options.png_compression = -1;
  EXPECT_NE(message(options).find("--png-compression -1"), std::string::npos);
  options.png_compression = 1;
  options.exr_compression = "dwaa";
  EXPECT_NE(message(options).find("--exr-compression dwaa"), std::string::npos);
  TemporaryFolder folder;
  EXPECT_THROW(write_texture_set(wave_set(), folder.path(), options), Error);
  EXPECT_TRUE(folder.entries().empty()) << "nothing written";
}

}  // namespace
}  // namespace texgen::core
