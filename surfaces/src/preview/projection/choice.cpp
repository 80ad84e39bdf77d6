#include "texgen/surfaces/preview/projection/choice.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>

#include "texgen/core/error.hpp"
#include "texgen/core/scaled_field.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::surfaces {

namespace {

std::string generator_of(const nlohmann::json& manifest) {
  const auto it = manifest.find("generator");
  return it != manifest.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// Sets baked by `texgen mesh` (and rd / synth on a mesh) record the atlas they fill.
bool baked_into_atlas(const nlohmann::json& manifest) {
  return manifest.contains("uv_layout");
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

Projection parse_projection(const std::string& name) {
  if (name == "uv") return Projection::uv;
  if (name == "triplanar") return Projection::triplanar;
  if (name == "direct") return Projection::direct;
  throw core::Error("--projection " + name, "unknown; valid: uv, triplanar, direct");
}

const char* projection_name(Projection projection) {
  switch (projection) {
    case Projection::uv:
      return "uv";
    case Projection::triplanar:
      return "triplanar";
    case Projection::direct:
      return "direct";
  }
  return "";
}

bool evaluable_anywhere(const nlohmann::json& manifest) {
  return generator_of(manifest).rfind("solid:", 0) == 0;
}

Projection default_projection(const nlohmann::json& manifest, bool mesh_has_uvs) {
  if (mesh_has_uvs) return Projection::uv;
  return evaluable_anywhere(manifest) ? Projection::direct : Projection::triplanar;
}

void check_projection(Projection projection, const nlohmann::json& manifest, bool mesh_has_uvs,
                      const std::string& mesh_name) {
  switch (projection) {
    case Projection::uv:
      if (!mesh_has_uvs) {
        throw core::Error("mesh " + mesh_name,
                          "has no uvs: use --projection triplanar (or direct for a solid "
                          "texture), or run `texgen mesh` first");
      }
      return;
    case Projection::direct:
      if (!evaluable_anywhere(manifest)) {
        throw core::Error("--projection direct (--direct)",
                          "needs a solid texture set (generator \"solid:...\"), but this set "
                          "was made by \"" +
                              generator_of(manifest) +
                              "\"; render its maps instead (--projection uv or triplanar)");
      }
      return;
    case Projection::triplanar:
      if (baked_into_atlas(manifest)) {
        const auto mesh = manifest.find("mesh");
        const std::string source = mesh != manifest.end() && mesh->is_object()
                                       ? mesh->value("source", std::string("its mesh"))
                                       : std::string("its mesh");
        throw core::Error("--projection triplanar",
                          "the set is baked into the uv atlas of " + source +
                              ", not a tile; render it on that mesh (--projection uv)" +
                              (evaluable_anywhere(manifest) ? " or with --projection direct" : ""));
      }
      return;
  }
}

ObjectFrame projection_frame(const nlohmann::json& manifest, const SurfaceMesh& mesh,
                             bool use_recorded_frame, double texture_scale) {
  if (!(texture_scale >= 0.0) || !std::isfinite(texture_scale)) {
    throw core::Error("--texture-scale " + number_text(texture_scale),
                      "must be > 0 texture units per object unit (0 = from the set / mesh)");
  }
  ObjectFrame frame = unit_object_frame(mesh);
  const auto recorded = manifest.find("object_frame");
  if (use_recorded_frame && recorded != manifest.end()) {
    const nlohmann::json& f = *recorded;
    const bool valid = f.is_object() && f.contains("origin") && f["origin"].is_array() &&
                       f["origin"].size() == 3 && f["origin"][0].is_number() &&
                       f["origin"][1].is_number() && f["origin"][2].is_number() &&
                       f.contains("scale") && f["scale"].is_number();
    const double scale = valid ? f["scale"].get<double>() : 0.0;
    const glm::dvec3 origin =
        valid ? glm::dvec3(f["origin"][0].get<double>(), f["origin"][1].get<double>(),
                           f["origin"][2].get<double>())
              : glm::dvec3(0.0);
    if (!valid || !(scale > 0.0) || !std::isfinite(scale) || !std::isfinite(origin.x) ||
        !std::isfinite(origin.y) || !std::isfinite(origin.z)) {
      throw core::Error("manifest \"object_frame\"",
                        "must be {\"origin\": [x, y, z], \"scale\": s} with finite numbers and "
                        "s > 0, got " +
                            f.dump());
    }
    frame.origin = origin;
    frame.scale = scale;
  }
  if (texture_scale > 0.0) frame.scale = texture_scale;
  return frame;
}

std::unique_ptr<core::Field> direct_field(const nlohmann::json& manifest,
                                          const ObjectFrame& frame) {
  check_projection(Projection::direct, manifest, true, "");
  nlohmann::json parameters = manifest.value("parameters", nlohmann::json::object());
  procedural::SolidOptions options;
  if (parameters.contains("seed") && parameters["seed"].is_number_unsigned()) {
    options.seed = parameters["seed"].get<std::uint64_t>();
  }
  if (parameters.contains("tile_period") && parameters["tile_period"].is_number()) {
    options.tile_period = parameters["tile_period"].get<double>();
  }
  for (const char* key : {"seed", "tile_period", "tiling_adjustments"}) parameters.erase(key);
  std::shared_ptr<const core::Field> solid =
      procedural::make_solid(generator_of(manifest).substr(6), parameters, options);
  return std::make_unique<core::ScaledField>(std::move(solid), frame.origin, frame.scale);
}

TriplanarMapping triplanar_mapping(const nlohmann::json& manifest, const ObjectFrame& frame,
                                   double sharpness) {
  if (!(sharpness >= 1.0 && sharpness <= 64.0)) {
    throw core::Error("--triplanar-sharpness " + number_text(sharpness), "must be in [1, 64]");
  }
  double extent = 1.0;
  const auto it = manifest.find("extent");
  if (it != manifest.end() && it->is_number() && it->get<double>() > 0.0 &&
      std::isfinite(it->get<double>())) {
    extent = it->get<double>();
  }
  // A --region crop of w x h texels of a size x size image is w / size of the extent wide.
  double width_share = 1.0, aspect = 1.0;
  const auto region = manifest.find("region");
  const auto size = manifest.find("size");
  if (region != manifest.end() && region->is_object() && size != manifest.end() &&
      size->is_number() && size->get<double>() > 0.0) {
    const double w = region->value("width", 0.0), h = region->value("height", 0.0);
    if (w > 0.0 && h > 0.0 && std::isfinite(w) && std::isfinite(h)) {
      width_share = w / size->get<double>();
      aspect = h / w;
    }
  }
  TriplanarMapping mapping;
  mapping.origin = frame.origin;
  mapping.tiles_per_unit = frame.scale / (extent * width_share);
  mapping.aspect = aspect;
  mapping.sharpness = sharpness;
  return mapping;
}

}  // namespace texgen::surfaces
