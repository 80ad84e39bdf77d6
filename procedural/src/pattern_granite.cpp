// Granite (POV-Ray / RenderMan Companion): sum over 6 octaves of |0.5 - N(4 * 2^i p)| / 2^i
// with N in [0, 1]. With n = 2N - 1 in [-1, 1] that is (1/2) sum |n(f_i p)| / 2^i: the
// turbulence fractal (gain 1/2, lacunarity 2), which the noise API normalises to [0, 1].

#include "pattern_catalog.h"
#include "solid_field.h"
#include "solid_noise_params.h"

namespace texgen::procedural::solid_impl {
namespace {

// Granite values: median ~0.19, 90% below ~0.33. Low values form thin networks (grey
// quartz), middle values pink feldspar grains, the top ~8% compact black mica specks.
nlohmann::json pink_granite_ramp() {
  return nlohmann::json::parse(R"([
    {"t": 0.0, "color": "#5e5c62"},
    {"t": 0.1, "color": "#9a989e"},
    {"t": 0.14, "color": "#c4b4b0"},
    {"t": 0.17, "color": "#c48a7c"},
    {"t": 0.27, "color": "#dba494"},
    {"t": 0.33, "color": "#a87a6e"},
    {"t": 0.355, "color": "#2a2426"},
    {"t": 1.0, "color": "#121012"}
  ])");
}

class GraniteField final : public SolidField {
 public:
  GraniteField(nlohmann::json manifest, float amplitude, double tile_period, NoiseSpec noise,
               ColorRamp ramp)
      : SolidField("granite", std::move(manifest), amplitude, tile_period),
        noise_(noise),
        ramp_(std::move(ramp)) {}

 private:
  void evaluate_chunk(const PointChunk& points, std::span<core::FieldSample> out) const override {
    NoiseChunk noise;
    evaluate_noise(noise_, points, noise);
    for (std::size_t i = 0; i < points.count; ++i) {
      const float g = noise.value[i];
      const bool inside = g > 0.0f && g < 1.0f;
      const float t = inside ? g : (g <= 0.0f ? 0.0f : 1.0f);
      core::FieldSample& sample = out[i];
      sample.color = ramp_.evaluate(t);
      sample.height = amplitude() * (2.0f * t - 1.0f);
      sample.height_gradient = inside ? 2.0f * amplitude() * noise.gradient(i) : glm::vec3(0.0f);
    }
  }

  Noise noise_;  // planned once, evaluated per chunk
  ColorRamp ramp_;
};

}  // namespace

PatternInfo granite_info() {
  PatternInfo info{"granite", "speckled granite: POV-Ray's 1/f sum of |noise| over 6 octaves", {}};
  auto& p = info.parameters;
  add_fractal_parameters(p, "", "granite noise", {20.0, 6.0, 2.0, 0.5});
  add_warp_parameters(p, 0.0, 4.0);
  p.push_back(number_parameter("amplitude", "object units",
                               "height relief: height = amplitude * (2 g - 1), g the granite "
                               "value in [0, 1]",
                               0.001, 1.0e-6, 1000.0));
  p.push_back(ramp_parameter("color_ramp", "colour at t = g, the granite value (mostly 0.05..0.45)",
                             pink_granite_ramp()));
  return info;
}

std::unique_ptr<core::Field> make_granite(ParameterReader& parameters,
                                          const SolidOptions& options) {
  const NoiseSpec noise =
      read_noise(parameters, {"", Basis::gradient, Fractal::turbulence, options.seed, true},
                 options.tile_period);
  validate_noise(parameters, noise);
  const auto amplitude = static_cast<float>(parameters.number("amplitude"));
  return std::make_unique<GraniteField>(manifest_parameters(parameters, options), amplitude,
                                        options.tile_period, noise, parameters.ramp("color_ramp"));
}

}  // namespace texgen::procedural::solid_impl
