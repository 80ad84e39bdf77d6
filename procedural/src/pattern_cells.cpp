// Cells: Worley cellular noise through a colour ramp. F2 - F1 (distance to the second
// nearest feature point minus the nearest) is 0 on the cell borders: cracks, mortar,
// cobblestones; F1 gives round cells. Fine fBm detail roughens the stones.

#include <algorithm>

#include "pattern_catalog.h"
#include "solid_field.h"
#include "solid_noise_params.h"
#include "solid_seed.h"
#include "solid_warp.h"

namespace texgen::procedural::solid_impl {
namespace {

// Dark mortar where t = value_scale * (F2 - F1) is near 0 (cell borders), grey stone inside.
nlohmann::json stone_ramp() {
  return nlohmann::json::parse(R"([
    {"t": 0.0, "color": "#2a2622"},
    {"t": 0.05, "color": "#4a443d"},
    {"t": 0.12, "color": "#7d766c"},
    {"t": 0.4, "color": "#9a9389"},
    {"t": 1.0, "color": "#b8b1a6"}
  ])");
}

struct CellsShape {
  float value_scale = 1.0f;  // ramp units per cell distance
  float detail = 0.0f;       // ramp units per unit of detail noise
  float bevel = 0.0f;        // width of the rounded stone edge, in scaled cell value
};

class CellsField final : public SolidField {
 public:
  CellsField(nlohmann::json manifest, float amplitude, double tile_period, NoiseSpec cells,
             GradientWarp warp, NoiseSpec detail, CellsShape shape, ColorRamp ramp)
      : SolidField("cells", std::move(manifest), amplitude, tile_period),
        cells_(cells),
        warp_(warp),
        detail_(detail),
        shape_(shape),
        ramp_(std::move(ramp)) {}

 private:
  void evaluate_chunk(const PointChunk& points, std::span<core::FieldSample> out) const override {
    NoiseChunk detail;
    if (shape_.detail > 0.0f) evaluate_noise(detail_, points, detail);  // else stays 0
    PointChunk warped = points;
    WarpJacobian jacobian;
    warp_.apply(warped, jacobian);
    NoiseChunk cells;
    evaluate_noise(cells_, warped, cells);
    for (std::size_t i = 0; i < points.count; ++i) {
      const glm::vec3 value_gradient =
          warp_.active() ? jacobian.pull_back(i, cells.gradient(i)) : cells.gradient(i);
      const float scaled = shape_.value_scale * cells.value[i];
      const float d = shape_.detail * detail.value[i];
      const glm::vec3 d_gradient = shape_.detail * detail.gradient(i);

      core::FieldSample& sample = out[i];
      sample.color = ramp_.evaluate(scaled + d);  // clamps t to [0, 1]

      // Relief: the clamped cell value through the bevel profile, plus the detail.
      const bool scaled_inside = scaled > 0.0f && scaled < 1.0f;
      const float c = std::clamp(scaled, 0.0f, 1.0f);
      const glm::vec3 c_gradient =
          scaled_inside ? shape_.value_scale * value_gradient : glm::vec3(0.0f);
      float profile = c;
      float profile_slope = 1.0f;
      if (shape_.bevel > 0.0f) {
        const float u = std::max(1.0f - c / shape_.bevel, 0.0f);
        profile = 1.0f - u * u;
        profile_slope = 2.0f * u / shape_.bevel;
      }
      const float relief = 2.0f * profile - 1.0f + 2.0f * d;
      const bool relief_inside = relief > -1.0f && relief < 1.0f;
      sample.height = amplitude() * std::clamp(relief, -1.0f, 1.0f);
      sample.height_gradient = relief_inside
                                   ? 2.0f * amplitude() * (profile_slope * c_gradient + d_gradient)
                                   : glm::vec3(0.0f);
    }
  }

  Noise cells_;  // planned once, evaluated per chunk
  GradientWarp warp_;
  Noise detail_;  // planned once, evaluated per chunk
  CellsShape shape_;
  ColorRamp ramp_;
};

CellFeature feature_named(const std::string& name) {
  if (name == "f1") return CellFeature::f1;
  if (name == "f2") return CellFeature::f2;
  return CellFeature::f2_minus_f1;
}

CellDistance distance_named(const std::string& name) {
  if (name == "manhattan") return CellDistance::manhattan;
  if (name == "chebyshev") return CellDistance::chebyshev;
  return CellDistance::euclidean;
}

}  // namespace

PatternInfo cells_info() {
  PatternInfo info{
      "cells", "Worley cells: cracks, mortar and cobblestones (F2 - F1) or cells (F1)", {}};
  auto& p = info.parameters;
  p.push_back(choice_parameter("feature",
                               "which distances: f2_minus_f1 = 0 on cell borders (cracks), "
                               "f1 = 0 at cell centres",
                               "f2_minus_f1", {"f2_minus_f1", "f1", "f2"}));
  p.push_back(choice_parameter("distance", "distance metric", "euclidean",
                               {"euclidean", "manhattan", "chebyshev"}));
  p.push_back(number_parameter("frequency", "cells/unit",
                               "feature-point cells per object unit (tileable: whole cells per "
                               "tile)",
                               6.0, 0.001, 100000.0));
  p.push_back(number_parameter("jitter", "cells",
                               "how far feature points stray from their cell centres (0 = a "
                               "regular grid)",
                               1.0, 0.0, 1.0));
  p.push_back(number_parameter("value_scale", "",
                               "ramp coordinate per cell distance: t = value_scale * value + "
                               "detail_amplitude * detail, clamped to [0, 1]",
                               1.0, 0.0, 1000.0));
  p.push_back(number_parameter("bevel", "",
                               "relief: stones rise over this much of the scaled cell value, "
                               "rounded, then stay flat (0 = the relief follows the value "
                               "linearly)",
                               0.3, 0.0, 1.0));
  p.push_back(number_parameter("detail_amplitude", "",
                               "ramp coordinate per unit of the fBm detail noise (0 = none)", 0.08,
                               0.0, 100.0));
  add_fractal_parameters(p, "detail_", "detail noise", {24.0, 4.0, 2.0, 0.5});
  add_warp_parameters(p, 0.03, 3.0);
  p.push_back(
      number_parameter("amplitude", "object units",
                       "height relief: amplitude * (2 bevel_profile(value_scale * value) - 1 + 2 "
                       "detail_amplitude * detail), clamped to [-amplitude, amplitude]",
                       0.004, 1.0e-6, 1000.0));
  p.push_back(ramp_parameter("color_ramp", "colour at t (see value_scale)", stone_ramp()));
  return info;
}

std::unique_ptr<core::Field> make_cells(ParameterReader& parameters, const SolidOptions& options) {
  NoiseRecipe cells_recipe{"", Basis::cellular, Fractal::none, options.seed, false};
  cells_recipe.single_octave = true;
  NoiseSpec cells = read_noise(parameters, cells_recipe, options.tile_period);
  cells.basis.feature = feature_named(parameters.choice("feature"));
  cells.basis.distance = distance_named(parameters.choice("distance"));
  cells.basis.jitter = static_cast<float>(parameters.number("jitter"));
  validate_noise(parameters, cells);
  const GradientWarp warp(parameters, options.seed, options.tile_period);

  const NoiseSpec detail = read_noise(
      parameters, {"detail_", Basis::gradient, Fractal::fbm, derive_seed(options.seed, 1), false},
      options.tile_period);
  validate_noise(parameters, detail);

  CellsShape shape;
  shape.value_scale = static_cast<float>(parameters.number("value_scale"));
  shape.detail = static_cast<float>(parameters.number("detail_amplitude"));
  shape.bevel = static_cast<float>(parameters.number("bevel"));
  const auto amplitude = static_cast<float>(parameters.number("amplitude"));
  return std::make_unique<CellsField>(manifest_parameters(parameters, options), amplitude,
                                      options.tile_period, cells, warp, detail, shape,
                                      parameters.ramp("color_ramp"));
}

}  // namespace texgen::procedural::solid_impl
