// Light files: every kind parses with its fields; unknown keys and bad values are refused
// naming the problem and the valid choices.

#include <gtest/gtest.h>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/lights.hpp"

namespace texgen::surfaces {
namespace {

using nlohmann::json;

std::string parse_error(const json& document) {
  try {
    parse_light_rig(document, "lights.json");
  } catch (const core::Error& error) {
    return error.what();
  }
  return "";
}

TEST(RenderLightFile, EveryLightKindParses) {
  const json document = json::parse(R"({
    "global_ambient": [0.1, 0.1, 0.2],
    "lights": [
      {"type": "ambient", "ambient": 0.2},
      {"type": "point", "name": "key", "position": [1, 2, 3], "diffuse": [1, 0.9, 0.8],
       "specular": 0.5, "kc": 1, "kl": 0.1, "kq": 0.01, "shadows": false},
      {"type": "directional", "direction": [0, -2, 0]},
      {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "cutoff": 20, "exponent": 5},
      {"type": "area", "position": [0, 4, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "samples": 3}
    ]})");
  const LightRig rig = parse_light_rig(document, "lights.json");
  ASSERT_EQ(rig.lights.size(), 5u);
  EXPECT_EQ(rig.global_ambient, glm::vec3(0.1f, 0.1f, 0.2f));
  EXPECT_EQ(rig.lights[0].kind, LightKind::ambient);
  EXPECT_EQ(rig.lights[0].ambient, glm::vec3(0.2f));
  EXPECT_EQ(rig.lights[0].diffuse, glm::vec3(0.0f));
  EXPECT_EQ(rig.lights[1].name, "key");
  EXPECT_EQ(rig.lights[1].position, glm::dvec3(1, 2, 3));
  EXPECT_EQ(rig.lights[1].specular, glm::vec3(0.5f));
  EXPECT_DOUBLE_EQ(rig.lights[1].kl, 0.1);
  EXPECT_FALSE(rig.lights[1].shadows);
  EXPECT_EQ(rig.lights[2].direction, glm::dvec3(0, -1, 0)) << "directions are normalised";
  EXPECT_DOUBLE_EQ(rig.lights[3].cutoff_degrees, 20.0);
  EXPECT_DOUBLE_EQ(rig.lights[3].exponent, 5.0);
  EXPECT_EQ(rig.lights[4].samples, 3);
  // The JSON form parses back to the same lights.
  json again = {{"lights", json::array()}};
  for (const Light& light : rig.lights) again["lights"].push_back(to_json(light));
  const LightRig round_trip = parse_light_rig(again, "round trip");
  for (std::size_t i = 0; i < rig.lights.size(); ++i) {
    EXPECT_EQ(round_trip.lights[i].kind, rig.lights[i].kind);
    EXPECT_EQ(round_trip.lights[i].position, rig.lights[i].position);
    EXPECT_EQ(round_trip.lights[i].diffuse, rig.lights[i].diffuse);
  }
}

TEST(RenderLightFile, UnknownKeysAreRefusedListingTheValidOnes) {
  const std::string message = parse_error(
      json::parse(R"({"lights": [{"type": "point", "position": [0, 1, 0], "colour": 1}]})"));
  EXPECT_NE(message.find("colour"), std::string::npos) << message;
  EXPECT_NE(message.find("diffuse"), std::string::npos) << message;
  EXPECT_NE(parse_error(json::parse(R"({"lights": [], "sun": 1})")).find("global_ambient"),
            std::string::npos);
}

TEST(RenderLightFile, MalformedLightsAreRefused) {
  for (
      const char* text : {
          R"([])",
          R"({})",
          R"({"lights": [{"type": "laser"}]})",
          R"({"lights": [{"position": [0, 1, 0]}]})",
          R"({"lights": [{"type": "point"}]})",
          R"({"lights": [{"type": "point", "position": [0, 1]}]})",
          R"({"lights": [{"type": "point", "position": [0, 1, 0], "diffuse": -1}]})",
          R"({"lights": [{"type": "point", "position": [0, 1, 0], "kc": 0}]})",
          R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})",
          R"({"lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "cutoff": 95}]})",
          R"({"lights": [{"type": "area", "position": [0, 1, 0], "edge_u": [1, 0, 0], "edge_v": [2, 0, 0]}]})",
          R"({"lights": [{"type": "area", "position": [0, 1, 0], "samples": 2.5}]})",
          R"({"lights": [{"type": "point", "position": [0, 1, 0], "shadows": "yes"}]})",
      }) {
    EXPECT_FALSE(parse_error(json::parse(text)).empty()) << text;
  }
}

}  // namespace
}  // namespace texgen::surfaces
