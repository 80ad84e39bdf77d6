// Wood: concentric growth rings around an axis, rings = frac(ring_frequency * r +
// turbulence * n(p) + grain * g(p)), r the distance from the axis, n a smooth fBm that bends
// the rings, g a fine fBm stretched along the axis (the fibres) that roughens their edges;
// colour through a ramp of the ring phase, a smooth relief crest once per ring.
//
// Tileable: r is measured with periodic chords, each of x - x0 and y - y0 replaced by
// (T/π) sin(π (x - x0) / T). Near the axis that is the true distance (rings are circles);
// it is periodic with period T, smooth in r², and the rings close into one log per tile.
// This needs the axis along x, y or z (a slanted axis has no periodic distance).

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "pattern_catalog.h"
#include "solid_band_limit.h"
#include "solid_color.h"
#include "solid_field.h"
#include "solid_noise_params.h"
#include "solid_seed.h"
#include "solid_tiling.h"
#include "texgen/core/error.hpp"

namespace texgen::procedural::solid_impl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Light early wood (t = 0, just after a ring boundary) darkening into the dense late wood.
nlohmann::json oak_ramp() {
  return nlohmann::json::parse(R"([
    {"t": 0.0, "color": "#c89a64"},
    {"t": 0.45, "color": "#b9864f"},
    {"t": 0.75, "color": "#9a6636"},
    {"t": 0.92, "color": "#6e4322"},
    {"t": 1.0, "color": "#7e5029"}
  ])");
}

struct WoodShape {
  glm::dvec3 axis{0.0, 0.0, 1.0};  // unit
  glm::dvec3 origin{0.0};          // a point on the axis
  double ring_frequency = 1.0;     // rings per unit of radius
  double turbulence = 0.0;         // ring phase shift per unit of noise
  double grain = 0.0;              // ring phase shift per unit of grain noise
  double grain_stretch = 1.0;      // grain noise elongation along the axis
  double height_peak = 0.0;        // ring phase of the relief crest
  double tile_period = 0.0;        // 0 = plain distance
};

class WoodField final : public SolidField {
 public:
  WoodField(nlohmann::json manifest, float amplitude, double tile_period, NoiseSpec noise,
            NoiseSpec grain, WoodShape shape, ColorRamp ramp)
      : SolidField("wood", std::move(manifest), amplitude, tile_period),
        noise_(noise),
        grain_(grain),
        shape_(shape),
        ramp_(std::move(ramp)),
        mean_color_(mean_color(ramp_, [](double u) { return u; })) {}

 private:
  void evaluate_chunk(const PointChunk& points, std::span<core::FieldSample> out) const override {
    NoiseChunk noise;
    evaluate_noise(noise_, points, noise);
    NoiseChunk grain;
    if (shape_.grain > 0.0) evaluate_grain(points, grain);  // else stays 0
    for (std::size_t i = 0; i < points.count; ++i) {
      const glm::dvec3 d = points.position(i) - shape_.origin;
      glm::dvec3 q = d;       // offset from the axis (chords when tileable)
      glm::dvec3 dq_dp{1.0};  // its derivative, per axis
      if (shape_.tile_period > 0.0) {
        for (int axis = 0; axis < 2; ++axis) {
          const double angle =
              kPi * wrap_to_period(d[axis], shape_.tile_period) / shape_.tile_period;
          q[axis] = shape_.tile_period / kPi * std::sin(angle);
          dq_dp[axis] = std::cos(angle);
        }
      }
      const glm::dvec3 perpendicular = q - glm::dot(q, shape_.axis) * shape_.axis;
      const double r = glm::length(perpendicular);
      const glm::dvec3 r_gradient = r > 0.0 ? perpendicular / r * dq_dp : glm::dvec3(0.0);

      const double rings = shape_.ring_frequency * r +
                           shape_.turbulence * static_cast<double>(noise.value[i]) +
                           shape_.grain * static_cast<double>(grain.value[i]);
      const glm::dvec3 rings_gradient = shape_.ring_frequency * r_gradient +
                                        shape_.turbulence * glm::dvec3(noise.gradient(i)) +
                                        shape_.grain * glm::dvec3(grain.gradient(i));
      const auto phase = static_cast<float>(rings - std::floor(rings));
      const double crest = kTwoPi * (rings - shape_.height_peak);
      const float weight = band_limit_weight(shape_.ring_frequency, points.footprint[i]);

      core::FieldSample& sample = out[i];
      sample.color = mix_color(mean_color_, ramp_.evaluate(phase), weight);
      sample.height = amplitude() * weight * static_cast<float>(std::cos(crest));
      sample.height_gradient = glm::vec3(-static_cast<double>(amplitude() * weight) *
                                         std::sin(crest) * kTwoPi * rings_gradient);
    }
  }

  Noise noise_;  // planned once, evaluated per chunk
  // The grain noise at p with the along-axis coordinate shrunk by grain_stretch, and its
  // gradient with respect to p (the chain rule through that linear map).
  void evaluate_grain(const PointChunk& points, NoiseChunk& grain) const {
    const double shrink = 1.0 - 1.0 / shape_.grain_stretch;
    PointChunk squeezed = points;
    for (std::size_t i = 0; i < points.count; ++i) {
      const glm::dvec3 q =
          points.position(i) - shrink * glm::dot(points.position(i), shape_.axis) * shape_.axis;
      squeezed.x[i] = q.x;
      squeezed.y[i] = q.y;
      squeezed.z[i] = q.z;
    }
    evaluate_noise(grain_, squeezed, grain);
    for (std::size_t i = 0; i < points.count; ++i) {
      const glm::dvec3 g(grain.gradient(i));
      const glm::dvec3 pulled = g - shrink * glm::dot(g, shape_.axis) * shape_.axis;
      grain.dx[i] = static_cast<float>(pulled.x);
      grain.dy[i] = static_cast<float>(pulled.y);
      grain.dz[i] = static_cast<float>(pulled.z);
    }
  }

  Noise grain_;  // planned once, evaluated per chunk
  WoodShape shape_;
  ColorRamp ramp_;
  glm::vec3 mean_color_;
};

// With the axis along x or y the squeezed coordinate has period T / stretch: give that axis
// its own whole number of lattice cells per tile and the stretch that makes it exact.
void stretch_grain_periodically(ParameterReader& parameters, NoiseSpec& grain, WoodShape& shape) {
  for (std::size_t axis = 0; axis < 2; ++axis) {
    if (shape.axis[static_cast<int>(axis)] == 0.0) continue;
    const double cells = static_cast<double>(grain.basis.period[axis]);  // f * T, whole
    const double squeezed_cells = std::max(1.0, std::round(cells / shape.grain_stretch));
    grain.basis.period[axis] = static_cast<std::int32_t>(squeezed_cells);
    shape.grain_stretch = cells / squeezed_cells;
    parameters.adjust("grain_stretch", shape.grain_stretch);
  }
}

bool along_coordinate_axis(const glm::dvec3& unit) {
  int zeros = 0;
  for (int axis = 0; axis < 3; ++axis) zeros += unit[axis] == 0.0 ? 1 : 0;
  return zeros == 2;
}

}  // namespace

PatternInfo wood_info() {
  PatternInfo info{"wood", "growth rings around an axis, disturbed by noise", {}};
  auto& p = info.parameters;
  p.push_back(number_parameter("ring_frequency", "rings/unit",
                               "growth rings per object unit of distance from the axis", 16.0,
                               0.001, 100000.0));
  p.push_back(vector_parameter("axis", "",
                               "direction of the trunk's axis (normalised; not 0; tileable: "
                               "along x, y or z)",
                               {0.0, 0.0, 1.0}, -1.0e6, 1.0e6));
  p.push_back(vector_parameter("axis_origin", "object units",
                               "a point on the axis; the default is the centre of the unit tile",
                               {0.5, 0.5, 0.0}, -1.0e6, 1.0e6));
  p.push_back(number_parameter("turbulence", "rings",
                               "how far the noise shifts the rings, in ring widths", 0.6, 0.0,
                               1000.0));
  add_fractal_parameters(p, "", "ring noise", {2.5, 4.0, 2.0, 0.5});
  p.push_back(number_parameter("grain", "rings",
                               "how far the fine grain noise shifts the rings' edges, in ring "
                               "widths (0 = smooth rings)",
                               0.08, 0.0, 100.0));
  add_fractal_parameters(p, "grain_", "grain noise", {40.0, 3.0, 2.0, 0.5});
  p.push_back(number_parameter("grain_stretch", "",
                               "elongation of the grain along the axis, like fibres (tileable "
                               "with the axis along x or y: adjusted for whole cycles per tile)",
                               8.0, 1.0, 1000.0));
  add_warp_parameters(p, 0.0, 2.0);
  p.push_back(number_parameter("height_peak", "rings",
                               "ring phase (0 = early wood .. 1 = late wood) of the relief's "
                               "crest: height = amplitude * cos(2π (rings - height_peak))",
                               0.85, 0.0, 1.0));
  p.push_back(number_parameter("amplitude", "object units", "height of the ring relief", 0.0005,
                               1.0e-6, 1000.0));
  p.push_back(ramp_parameter("color_ramp", "colour at t = ring phase: 0 early wood .. 1 late wood",
                             oak_ramp()));
  return info;
}

std::unique_ptr<core::Field> make_wood(ParameterReader& parameters, const SolidOptions& options) {
  WoodShape shape;
  const glm::dvec3 axis = parameters.vector("axis");
  if (glm::length(axis) == 0.0) {
    throw core::Error(parameters.subject("axis"), "is [0, 0, 0]; give a non-zero direction");
  }
  shape.axis = glm::normalize(axis);
  if (options.tile_period > 0.0 && !along_coordinate_axis(shape.axis)) {
    throw core::Error(parameters.subject("axis"),
                      "must be along x, y or z (e.g. [0, 0, 1]) for a tileable texture; a "
                      "slanted trunk does not repeat");
  }
  shape.origin = parameters.vector("axis_origin");
  shape.ring_frequency = parameters.number("ring_frequency");
  shape.turbulence = parameters.number("turbulence");
  shape.grain = parameters.number("grain");
  shape.height_peak = parameters.number("height_peak");
  shape.tile_period = options.tile_period;
  const NoiseSpec noise = read_noise(
      parameters, {"", Basis::gradient, Fractal::fbm, options.seed, true}, options.tile_period);
  validate_noise(parameters, noise);
  NoiseSpec grain = read_noise(
      parameters, {"grain_", Basis::gradient, Fractal::fbm, derive_seed(options.seed, 1), false},
      options.tile_period);
  shape.grain_stretch = parameters.number("grain_stretch");
  if (options.tile_period > 0.0) stretch_grain_periodically(parameters, grain, shape);
  validate_noise(parameters, grain);
  const auto amplitude = static_cast<float>(parameters.number("amplitude"));
  return std::make_unique<WoodField>(manifest_parameters(parameters, options), amplitude,
                                     options.tile_period, noise, grain, shape,
                                     parameters.ramp("color_ramp"));
}

}  // namespace texgen::procedural::solid_impl
