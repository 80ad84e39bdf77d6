// The presets shipped in procedural/presets load and build with make_solid.

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "texgen/core/error.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

using nlohmann::json;

const std::filesystem::path kPresetDir =
    std::filesystem::path(TEXGEN_SOURCE_DIR) / "procedural/presets";

TEST(SolidPresetTest, EveryShippedPresetBuilds) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kPresetDir)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const SolidPreset preset = load_solid_preset(entry.path().string());
    // <pattern>-<variant>.json
    EXPECT_EQ(entry.path().stem().string().rfind(preset.pattern + "-", 0), 0u);
    SolidOptions options;
    options.seed = preset.seed.value_or(0);
    EXPECT_NO_THROW(make_solid(preset.pattern, preset.parameters, options));
    options.tile_period = 1.0;
    EXPECT_NO_THROW(make_solid(preset.pattern, preset.parameters, options)) << "tileable";
  }
  EXPECT_GE(count, 6);
}

TEST(SolidPresetTest, TheNamedPresetsShip) {
  const std::vector<std::string> names = solid_preset_names();
  const std::set<std::string> shipped(names.begin(), names.end());
  for (const char* name : {"marble-white", "marble-green", "granite-pink", "wood-oak",
                           "cells-cobblestone", "clouds-sky"}) {
    EXPECT_TRUE(shipped.count(name)) << name;
  }
}

TEST(SolidPresetTest, TheDataFolderHoldsEverySourcePreset) {
  // The build copies procedural/presets to <build>/share/texgen/presets/solid, where a
  // build-tree or installed binary finds them (core::data_directory), not in the sources.
  std::set<std::string> source;
  for (const auto& entry : std::filesystem::directory_iterator(kPresetDir)) {
    if (entry.path().extension() == ".json") source.insert(entry.path().stem().string());
  }
  const std::vector<std::string> names = solid_preset_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), source);
  EXPECT_NE(std::filesystem::weakly_canonical(solid_preset_directory()),
            std::filesystem::weakly_canonical(kPresetDir));
}

TEST(SolidPresetTest, LoadsByNameWithOrWithoutExtension) {
  EXPECT_EQ(load_solid_preset("wood-oak").pattern, "wood");
  EXPECT_EQ(load_solid_preset("wood-oak.json").pattern, "wood");
}

TEST(SolidPresetTest, UnknownNameListsTheShippedPresets) {
  try {
    load_solid_preset("marble-purple");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("marble-white"), std::string::npos) << e.what();
  }
}

TEST(SolidPresetTest, ParseChecksTheForm) {
  EXPECT_THROW(parse_solid_preset(json::array(), "p"), core::Error);
  EXPECT_THROW(parse_solid_preset(json{{"parameters", json::object()}}, "p"), core::Error);
  EXPECT_THROW(parse_solid_preset(json{{"pattern", "wood"}, {"seed", -1}}, "p"), core::Error);
  EXPECT_THROW(parse_solid_preset(json{{"pattern", "wood"}, {"params", json::object()}}, "p"),
               core::Error);
  const SolidPreset preset = parse_solid_preset(
      json{{"pattern", "wood"}, {"seed", 7}, {"parameters", {{"turbulence", 1}}}}, "p");
  EXPECT_EQ(preset.pattern, "wood");
  EXPECT_EQ(preset.seed, 7u);
  EXPECT_EQ(preset.parameters["turbulence"], 1);
}

TEST(SolidPresetTest, InvalidJsonFileIsAnError) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "texgen_solid_preset_test_bad.json";
  std::ofstream(path) << "{\"pattern\": ";
  EXPECT_THROW(load_solid_preset(path.string()), core::Error);
  std::filesystem::remove(path);
}

TEST(SolidPresetTest, ANumberBeyondADoubleIsAnErrorNotAnEscapingException) {
  // nlohmann reports 1e400 as out_of_range, not parse_error (found by the batch fuzzer in the
  // job-line reader, the same parse here).
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "texgen_solid_preset_test_overflow.json";
  std::ofstream(path) << "{\"pattern\": \"marble\", \"seed\": 1e400}";
  EXPECT_THROW(load_solid_preset(path.string()), core::Error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace texgen::procedural
