// Light files: JSON -> LightRig, with every key checked (format in docs/preview.md).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/lights.hpp"

namespace texgen::surfaces {

namespace {

using nlohmann::json;

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void require_keys(const json& object, const std::vector<std::string>& valid,
                  const std::string& where) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      throw core::Error(where, "unknown key \"" + key + "\"; valid keys: " + joined(valid));
    }
  }
}

double number(const json& value, const std::string& where, double min, double max) {
  if (!value.is_number()) throw core::Error(where, "must be a number");
  const double x = value.get<double>();
  if (!std::isfinite(x) || x < min || x > max) {
    std::ostringstream range;
    range << "must be in [" << min << ", " << max << "], got " << x;
    throw core::Error(where, range.str());
  }
  return x;
}

glm::dvec3 vector3(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3) {
    throw core::Error(where, "must be an array of 3 numbers [x, y, z]");
  }
  constexpr double kLarge = 1e15;
  return {number(value[0], where, -kLarge, kLarge), number(value[1], where, -kLarge, kLarge),
          number(value[2], where, -kLarge, kLarge)};
}

glm::dvec3 direction(const json& value, const std::string& where) {
  const glm::dvec3 d = vector3(value, where);
  const double length = glm::length(d);
  if (!(length > 1e-12)) throw core::Error(where, "must not be the zero vector");
  return d / length;
}

/// A colour: [r, g, b] or one number for grey, each >= 0.
glm::vec3 color(const json& value, const std::string& where) {
  constexpr double kMax = 1e6;
  if (value.is_number()) return glm::vec3(static_cast<float>(number(value, where, 0.0, kMax)));
  if (!value.is_array() || value.size() != 3) {
    throw core::Error(where, "must be a number >= 0 or an array [r, g, b] of numbers >= 0");
  }
  return {static_cast<float>(number(value[0], where, 0.0, kMax)),
          static_cast<float>(number(value[1], where, 0.0, kMax)),
          static_cast<float>(number(value[2], where, 0.0, kMax))};
}

const std::map<std::string, LightKind>& kinds() {
  static const std::map<std::string, LightKind> table{{"ambient", LightKind::ambient},
                                                      {"point", LightKind::point},
                                                      {"directional", LightKind::directional},
                                                      {"spot", LightKind::spot},
                                                      {"area", LightKind::area}};
  return table;
}

std::vector<std::string> valid_keys(LightKind kind) {
  std::vector<std::string> keys{"type", "name", "ambient"};
  if (kind == LightKind::ambient) return keys;
  for (const char* key : {"diffuse", "specular", "shadows"}) keys.emplace_back(key);
  if (kind != LightKind::directional) {
    for (const char* key : {"position", "kc", "kl", "kq"}) keys.emplace_back(key);
  }
  if (kind == LightKind::directional || kind == LightKind::spot) keys.emplace_back("direction");
  if (kind == LightKind::spot) {
    keys.emplace_back("cutoff");
    keys.emplace_back("exponent");
  }
  if (kind == LightKind::area) {
    for (const char* key : {"edge_u", "edge_v", "samples"}) keys.emplace_back(key);
  }
  return keys;
}

Light parse_light(const json& object, const std::string& where) {
  if (!object.is_object()) throw core::Error(where, "must be a JSON object");
  if (!object.contains("type") || !object["type"].is_string()) {
    throw core::Error(where, "needs \"type\": one of ambient, point, directional, spot, area");
  }
  const std::string type = object["type"].get<std::string>();
  const auto kind = kinds().find(type);
  if (kind == kinds().end()) {
    throw core::Error(where + " type \"" + type + "\"",
                      "unknown; valid types: ambient, point, directional, spot, area");
  }
  Light light;
  light.kind = kind->second;
  require_keys(object, valid_keys(light.kind), where);
  if (object.contains("name") && !object["name"].is_string()) {
    throw core::Error(where, "\"name\" must be text");
  }
  light.name = object.contains("name") ? object["name"].get<std::string>() : where;
  const std::string at = "light \"" + light.name + "\"";
  if (light.kind == LightKind::ambient) light.diffuse = light.specular = glm::vec3(0.0f);
  const auto get = [&](const char* key) -> const json* {
    return object.contains(key) ? &object[key] : nullptr;
  };
  if (const json* v = get("ambient")) light.ambient = color(*v, at + " ambient");
  if (const json* v = get("diffuse")) light.diffuse = color(*v, at + " diffuse");
  if (const json* v = get("specular")) light.specular = color(*v, at + " specular");
  if (const json* v = get("position")) light.position = vector3(*v, at + " position");
  if (const json* v = get("direction")) light.direction = direction(*v, at + " direction");
  if (const json* v = get("kc")) light.kc = number(*v, at + " kc", 0.0, 1e12);
  if (const json* v = get("kl")) light.kl = number(*v, at + " kl", 0.0, 1e12);
  if (const json* v = get("kq")) light.kq = number(*v, at + " kq", 0.0, 1e12);
  if (const json* v = get("cutoff")) light.cutoff_degrees = number(*v, at + " cutoff", 1e-6, 90.0);
  if (const json* v = get("exponent")) light.exponent = number(*v, at + " exponent", 0.0, 1e4);
  if (const json* v = get("edge_u")) light.edge_u = vector3(*v, at + " edge_u");
  if (const json* v = get("edge_v")) light.edge_v = vector3(*v, at + " edge_v");
  if (const json* v = get("samples")) {
    light.samples = static_cast<int>(number(*v, at + " samples", 1.0, 32.0));
    if (v->get<double>() != light.samples) {
      throw core::Error(at + " samples", "must be a whole number of samples per edge, 1..32");
    }
  }
  if (const json* v = get("shadows")) {
    if (!v->is_boolean()) throw core::Error(at + " shadows", "must be true or false");
    light.shadows = v->get<bool>();
  }
  if (light.kind != LightKind::directional && light.kind != LightKind::ambient &&
      !(light.kc + light.kl + light.kq > 0.0)) {
    throw core::Error(at + " attenuation", "kc + kl + kq must be > 0");
  }
  if (light.kind == LightKind::area &&
      !(glm::length(glm::cross(light.edge_u, light.edge_v)) > 0.0)) {
    throw core::Error(at + " edges", "edge_u and edge_v must span a rectangle (not parallel)");
  }
  if ((light.kind == LightKind::point || light.kind == LightKind::spot ||
       light.kind == LightKind::area) &&
      !get("position")) {
    throw core::Error(at, "needs \"position\": [x, y, z] in object units");
  }
  if ((light.kind == LightKind::directional || light.kind == LightKind::spot) &&
      !get("direction")) {
    throw core::Error(at, "needs \"direction\": [x, y, z], the way the light travels");
  }
  return light;
}

}  // namespace

LightRig parse_light_rig(const json& document, const std::string& context) {
  if (!document.is_object()) {
    throw core::Error(context, "a light file is a JSON object {\"global_ambient\", \"lights\"}");
  }
  require_keys(document, {"global_ambient", "lights"}, context);
  LightRig rig;
  if (document.contains("global_ambient")) {
    rig.global_ambient = color(document["global_ambient"], context + " global_ambient");
  }
  if (!document.contains("lights") || !document["lights"].is_array()) {
    throw core::Error(context, "needs \"lights\": an array of light objects");
  }
  for (std::size_t i = 0; i < document["lights"].size(); ++i) {
    const std::string where = context + " lights[" + std::to_string(i) + "]";
    rig.lights.push_back(parse_light(document["lights"][i], where));
  }
  return rig;
}

LightRig load_light_rig(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw core::Error(path.string(), "cannot open the light file");
  std::ostringstream text;
  text << file.rdbuf();
  const json document = json::parse(text.str(), nullptr, false);
  if (document.is_discarded()) throw core::Error(path.string(), "the light file is not valid JSON");
  return parse_light_rig(document, path.string());
}

json to_json(const Light& light) {
  static const char* const kNames[] = {"ambient", "point", "directional", "spot", "area"};
  const auto rgb = [](const glm::vec3& c) { return json::array({c.x, c.y, c.z}); };
  const auto xyz = [](const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); };
  json out{{"type", kNames[static_cast<int>(light.kind)]},
           {"name", light.name},
           {"ambient", rgb(light.ambient)}};
  if (light.kind == LightKind::ambient) return out;
  out["diffuse"] = rgb(light.diffuse);
  out["specular"] = rgb(light.specular);
  out["shadows"] = light.shadows;
  if (light.kind != LightKind::directional) {
    out["position"] = xyz(light.position);
    out["kc"] = light.kc;
    out["kl"] = light.kl;
    out["kq"] = light.kq;
  }
  if (light.kind == LightKind::directional || light.kind == LightKind::spot) {
    out["direction"] = xyz(light.direction);
  }
  if (light.kind == LightKind::spot) {
    out["cutoff"] = light.cutoff_degrees;
    out["exponent"] = light.exponent;
  }
  if (light.kind == LightKind::area) {
    out["edge_u"] = xyz(light.edge_u);
    out["edge_v"] = xyz(light.edge_v);
    out["samples"] = light.samples;
  }
  return out;
}

}  // namespace texgen::surfaces
