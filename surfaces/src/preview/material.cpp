// The "material" object of a texture set manifest.

#include <algorithm>
#include <cmath>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/material.hpp"

namespace texgen::surfaces {

namespace {

glm::vec3 coefficient(const nlohmann::json& value, const std::string& where) {
  const auto component = [&](const nlohmann::json& v) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0.0) {
      throw core::Error(where, "must be a number >= 0 or [r, g, b] of numbers >= 0");
    }
    return v.get<float>();
  };
  if (value.is_array() && value.size() == 3) {
    return {component(value[0]), component(value[1]), component(value[2])};
  }
  return glm::vec3(component(value));
}

}  // namespace

Material material_from_manifest(const nlohmann::json& manifest, const std::string& context) {
  Material material;
  if (!manifest.is_object() || !manifest.contains("material")) return material;
  const nlohmann::json& object = manifest["material"];
  const std::string where = context + " material";
  if (!object.is_object()) throw core::Error(where, "must be a JSON object");
  static const std::vector<std::string> kKeys{"ka",        "kd",    "ks",
                                              "shininess", "model", "reflectivity"};
  for (const auto& [key, value] : object.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      throw core::Error(where, "unknown key \"" + key +
                                   "\"; valid keys: ka, kd, ks, shininess, model, reflectivity");
    }
  }
  if (object.contains("ka")) material.ka = coefficient(object["ka"], where + " ka");
  if (object.contains("kd")) material.kd = coefficient(object["kd"], where + " kd");
  if (object.contains("ks")) material.ks = coefficient(object["ks"], where + " ks");
  if (object.contains("shininess")) {
    const nlohmann::json& v = object["shininess"];
    if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 10000.0)) {
      throw core::Error(where + " shininess", "must be a number in [0, 10000]");
    }
    material.shininess = v.get<double>();
  }
  if (object.contains("reflectivity")) {
    const nlohmann::json& v = object["reflectivity"];
    if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0)) {
      throw core::Error(where + " reflectivity", "must be a number in [0, 1]");
    }
    material.reflectivity = v.get<double>();
  }
  if (object.contains("model")) {
    const nlohmann::json& v = object["model"];
    if (v == "phong") {
      material.model = SpecularModel::phong;
    } else if (v == "blinn-phong") {
      material.model = SpecularModel::blinn_phong;
    } else {
      throw core::Error(where + " model", "must be \"phong\" or \"blinn-phong\"");
    }
  }
  return material;
}

}  // namespace texgen::surfaces
