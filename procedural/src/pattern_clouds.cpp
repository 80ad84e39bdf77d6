// Clouds: fBm of gradient noise through a sky-blue-to-white ramp.

#include <algorithm>

#include "pattern_catalog.h"
#include "solid_field.h"
#include "solid_noise_params.h"

namespace texgen::procedural::solid_impl {
namespace {

nlohmann::json sky_ramp() {
  return nlohmann::json::parse(R"([
    {"t": 0.0, "color": "#3f7fd0"},
    {"t": 0.35, "color": "#6fa3e3"},
    {"t": 0.55, "color": "#c9dcf2"},
    {"t": 0.75, "color": "#f4f7fb"},
    {"t": 1.0, "color": "#ffffff"}
  ])");
}

struct CloudsShape {
  float coverage = 0.5f;  // t where the noise is 0
  float contrast = 1.0f;  // t per unit of noise
};

class CloudsField final : public SolidField {
 public:
  CloudsField(nlohmann::json manifest, float amplitude, double tile_period, NoiseSpec noise,
              CloudsShape shape, ColorRamp ramp)
      : SolidField("clouds", std::move(manifest), amplitude, tile_period),
        noise_(noise),
        shape_(shape),
        ramp_(std::move(ramp)) {}

 private:
  void evaluate_chunk(const PointChunk& points, std::span<core::FieldSample> out) const override {
    NoiseChunk noise;
    evaluate_noise(noise_, points, noise);
    for (std::size_t i = 0; i < points.count; ++i) {
      const float v = noise.value[i];
      const bool inside = v > -1.0f && v < 1.0f;
      core::FieldSample& sample = out[i];
      sample.color = ramp_.evaluate(shape_.coverage + shape_.contrast * v);  // clamps t
      sample.height = amplitude() * std::clamp(v, -1.0f, 1.0f);
      sample.height_gradient = inside ? amplitude() * noise.gradient(i) : glm::vec3(0.0f);
    }
  }

  Noise noise_;  // planned once, evaluated per chunk
  CloudsShape shape_;
  ColorRamp ramp_;
};

}  // namespace

PatternInfo clouds_info() {
  PatternInfo info{"clouds", "fBm clouds in a blue sky", {}};
  auto& p = info.parameters;
  add_fractal_parameters(p, "", "cloud noise", {3.0, 8.0, 2.0, 0.5});
  add_warp_parameters(p, 0.08, 2.0);
  p.push_back(number_parameter("coverage", "",
                               "ramp coordinate where the noise is 0 (more = more cloud)", 0.45,
                               -10.0, 10.0));
  p.push_back(number_parameter("contrast", "",
                               "ramp coordinate per unit of noise: t = coverage + contrast * "
                               "noise, clamped to [0, 1]",
                               1.6, 0.0, 1000.0));
  p.push_back(number_parameter("amplitude", "object units",
                               "height relief: height = amplitude * noise (noise in [-1, 1])", 0.01,
                               1.0e-6, 1000.0));
  p.push_back(
      ramp_parameter("color_ramp", "colour at t: 0 clear sky .. 1 white cloud", sky_ramp()));
  return info;
}

std::unique_ptr<core::Field> make_clouds(ParameterReader& parameters, const SolidOptions& options) {
  const NoiseSpec noise = read_noise(
      parameters, {"", Basis::gradient, Fractal::fbm, options.seed, true}, options.tile_period);
  validate_noise(parameters, noise);
  CloudsShape shape;
  shape.coverage = static_cast<float>(parameters.number("coverage"));
  shape.contrast = static_cast<float>(parameters.number("contrast"));
  const auto amplitude = static_cast<float>(parameters.number("amplitude"));
  return std::make_unique<CloudsField>(manifest_parameters(parameters, options), amplitude,
                                       options.tile_period, noise, shape,
                                       parameters.ramp("color_ramp"));
}

}  // namespace texgen::procedural::solid_impl
