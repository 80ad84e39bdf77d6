// --png-compression and --exr-compression on the commands that write a texture set besides
// `texgen solid` (rd, synth, mesh; rd and synth also on a mesh): the levels reach the files
// and the manifest, the maps decode to the same values at any level, and a value out of range
// is one line naming the option with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "cli_test_support.hpp"

namespace texgen::cli::testing {
namespace {

/// A command that writes a set, and the stem of its files.
struct SetCommand {
  std::string arguments;  ///< without -o and the compression options
  std::string stem;
};

/// Writes a 32x32 RGB exemplar of diagonal bands with hashed noise.
void write_banded_sample(const std::filesystem::path& path) {
  OIIO::ImageBuf image(OIIO::ImageSpec(32, 32, 3, OIIO::TypeDesc::UINT8));
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const unsigned hash =
          (static_cast<unsigned>(x) * 73856093u) ^ (static_cast<unsigned>(y) * 19349663u);
      const float band = static_cast<float>((x + y) % 8) / 8.0f;
      const float rgb[3] = {band, 0.5f * band + 0.25f, static_cast<float>(hash % 256u) / 255.0f};
      image.setpixel(x, y, rgb, 3);
    }
  }
  ASSERT_TRUE(image.write(path.string()));
}

/// The commands under test, run inside `sandbox` (which holds sample.png and torus.obj).
std::vector<SetCommand> set_commands(const Sandbox& sandbox) {
  write_banded_sample(sandbox.work() / "sample.png");
  EXPECT_EQ(sandbox.run("-q mesh --size 64 --name torus -o mesh").exit_code, 0);
  return {
      {"rd spots --size 48 --set domain=40", "spots"},
      {"rd spots --mesh mesh/torus.obj --size 48", "torus"},
      {"synth sample.png --size 48 --seed 2", "sample"},
      {"synth sample.png --mesh mesh/torus.obj --size 48 --seed 2", "torus"},
      {"mesh --size 48", "torus"},
  };
}

TEST(CliCompressionOptions, TheLevelsReachTheFilesAndTheManifestAndTheMapsStayTheSame) {
  const Sandbox sandbox;
  for (const SetCommand& command : set_commands(sandbox)) {
    SCOPED_TRACE(command.arguments);
    const RunResult stored = sandbox.run("-q " + command.arguments +
                                         " -o stored --png-compression 0 --exr-compression zip");
    ASSERT_EQ(stored.exit_code, 0) << stored.err;
    const RunResult deflated = sandbox.run("-q " + command.arguments + " -o deflated");
    ASSERT_EQ(deflated.exit_code, 0) << deflated.err;

    const std::filesystem::path a = sandbox.work() / "stored", b = sandbox.work() / "deflated";
    const nlohmann::json manifest = read_json(a / (command.stem + ".json"));
    EXPECT_EQ(manifest["compression"]["png_level"], 0);
    EXPECT_EQ(manifest["compression"]["exr"], "zip");
    const nlohmann::json defaults = read_json(b / (command.stem + ".json"));
    EXPECT_EQ(defaults["compression"]["png_level"], 2);
    EXPECT_EQ(defaults["compression"]["exr"], "none");

    for (const char* map : {"_basecolor.png", "_height.png", "_normal.png", "_displacement.exr"}) {
      const std::string file = command.stem + map;
      EXPECT_EQ(decode(a / file).values, decode(b / file).values) << file;
    }
    // Level 0 stores the rows: larger than the default's deflated ones.
    EXPECT_GT(std::filesystem::file_size(a / (command.stem + "_height.png")),
              std::filesystem::file_size(b / (command.stem + "_height.png")));
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
  }
}

TEST(CliCompressionOptions, ValuesOutOfRangeAreOneLineNamingTheOptionAndWriteNothing) {
  const Sandbox sandbox;
  for (const SetCommand& command : set_commands(sandbox)) {
    SCOPED_TRACE(command.arguments);
    EXPECT_NE(expect_refused(sandbox, command.arguments + " -o out --png-compression 10")
                  .find("--png-compression"),
              std::string::npos);
    EXPECT_NE(expect_refused(sandbox, command.arguments + " -o out --exr-compression b44")
                  .find("--exr-compression"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace texgen::cli::testing
