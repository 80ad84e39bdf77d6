// Marble (Perlin 1985): sin(2π (vein_frequency · dot(p, direction) + turbulence · T(p)))
// through a colour ramp; T is turbulence noise (sum of |gradient noise|, in [0, 1]).

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "pattern_catalog.h"
#include "solid_band_limit.h"
#include "solid_color.h"
#include "solid_field.h"
#include "solid_noise_params.h"
#include "solid_tiling.h"
#include "texgen/core/error.hpp"

namespace texgen::procedural::solid_impl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double fraction(double x) {
  return x - std::floor(x);
}

// Veins are dark where sin(...) is near -1, so the dark stops sit close to t = 0.
nlohmann::json white_marble_ramp() {
  return nlohmann::json::parse(R"([
    {"t": 0.0, "color": "#3a3a3e"},
    {"t": 0.02, "color": "#6b6b70"},
    {"t": 0.08, "color": "#b4b4b6"},
    {"t": 0.3, "color": "#dcdcdc"},
    {"t": 1.0, "color": "#f6f5f2"}
  ])");
}

class MarbleField final : public SolidField {
 public:
  MarbleField(nlohmann::json manifest, float amplitude, double tile_period, NoiseSpec turbulence,
              glm::dvec3 wave, double turbulence_strength, ColorRamp ramp)
      : SolidField("marble", std::move(manifest), amplitude, tile_period),
        turbulence_(turbulence),
        wave_(wave),
        wave_frequency_(glm::length(wave)),
        turbulence_strength_(turbulence_strength),
        ramp_(std::move(ramp)),
        mean_color_(mean_color(ramp_, [](double u) { return 0.5 + 0.5 * std::sin(kTwoPi * u); })) {}

 private:
  void evaluate_chunk(const PointChunk& points, std::span<core::FieldSample> out) const override {
    NoiseChunk turbulence;
    evaluate_noise(turbulence_, points, turbulence);
    for (std::size_t i = 0; i < points.count; ++i) {
      // Each axis' phase is reduced to [0, 1) before anything is added to it, so p and
      // p + period give the same bits when the wave has whole cycles per period along x, y.
      const double linear =
          fraction(wave_.x * points.x[i]) + fraction(wave_.y * points.y[i]) + wave_.z * points.z[i];
      const double phase =
          fraction(linear) + turbulence_strength_ * static_cast<double>(turbulence.value[i]);
      const double s = std::sin(kTwoPi * phase);
      const double c = std::cos(kTwoPi * phase);
      const float weight = band_limit_weight(wave_frequency_, points.footprint[i]);
      const glm::dvec3 phase_gradient =
          wave_ + turbulence_strength_ * glm::dvec3(turbulence.gradient(i));
      core::FieldSample& sample = out[i];
      sample.color =
          mix_color(mean_color_, ramp_.evaluate(static_cast<float>(0.5 + 0.5 * s)), weight);
      sample.height = amplitude() * weight * static_cast<float>(s);
      sample.height_gradient =
          glm::vec3(static_cast<double>(amplitude() * weight) * c * kTwoPi * phase_gradient);
    }
  }

  Noise turbulence_;  // planned once, evaluated per chunk
  glm::dvec3 wave_;   // vein wave vector: cycles/unit along each axis
  double wave_frequency_;
  double turbulence_strength_;
  ColorRamp ramp_;
  glm::vec3 mean_color_;
};

}  // namespace

PatternInfo marble_info() {
  PatternInfo info{
      "marble", "veined marble: a sine of position along a direction, disturbed by turbulence", {}};
  auto& p = info.parameters;
  p.push_back(number_parameter("vein_frequency", "cycles/unit",
                               "veins per object unit along `direction` (tileable: the x and y "
                               "parts of vein_frequency * direction are rounded to whole "
                               "cycles per tile, which may turn the direction slightly)",
                               2.0, 0.0, 100000.0));
  p.push_back(vector_parameter("direction", "", "direction across the veins (normalised; not 0)",
                               {1.0, 0.5, 0.25}, -1.0e6, 1.0e6));
  p.push_back(number_parameter("turbulence", "cycles",
                               "how far the turbulence shifts the veins, in vein periods", 1.0, 0.0,
                               1000.0));
  add_fractal_parameters(p, "", "turbulence noise", {2.0, 6.0, 2.0, 0.5});
  add_warp_parameters(p, 0.0, 1.0);
  p.push_back(number_parameter("amplitude", "object units",
                               "height of the veins' relief: height = amplitude * sin(...)", 0.002,
                               1.0e-6, 1000.0));
  p.push_back(ramp_parameter("color_ramp", "colour at t = (1 + sin(...)) / 2; veins at t near 0",
                             white_marble_ramp()));
  return info;
}

std::unique_ptr<core::Field> make_marble(ParameterReader& parameters, const SolidOptions& options) {
  const double period = options.tile_period;
  const glm::dvec3 direction = parameters.vector("direction");
  if (glm::length(direction) == 0.0) {
    throw core::Error(parameters.subject("direction"), "is [0, 0, 0]; give a non-zero vector");
  }
  glm::dvec3 wave = parameters.number("vein_frequency") * glm::normalize(direction);
  if (period > 0.0) {
    wave.x = linear_frequency_for_period(wave.x, period);
    wave.y = linear_frequency_for_period(wave.y, period);
    const double frequency = glm::length(wave);
    parameters.adjust("vein_frequency", frequency);
    if (frequency > 0.0) {
      const glm::dvec3 d = wave / frequency;
      parameters.adjust("direction", nlohmann::json::array({d.x, d.y, d.z}));
    }
  }
  const NoiseSpec turbulence = read_noise(
      parameters, {"", Basis::gradient, Fractal::turbulence, options.seed, true}, period);
  validate_noise(parameters, turbulence);
  const auto amplitude = static_cast<float>(parameters.number("amplitude"));
  return std::make_unique<MarbleField>(
      manifest_parameters(parameters, options), amplitude, options.tile_period, turbulence, wave,
      parameters.number("turbulence"), parameters.ramp("color_ramp"));
}

}  // namespace texgen::procedural::solid_impl
