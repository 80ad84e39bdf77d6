#pragma once
// The common frame of every solid pattern: a core::Field that evaluates its samples in
// fixed-size chunks laid out for the noise batch API, plus its manifest data.

#include <array>
#include <cstddef>
#include <span>
#include <string>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/procedural/noise.hpp"

namespace texgen::procedural::solid_impl {

/// Samples per chunk: small enough for the stack, large enough for SIMD batches.
inline constexpr std::size_t kChunkSize = 256;

/// Positions (object units) and footprints of up to kChunkSize samples, as arrays.
struct PointChunk {
  std::size_t count = 0;
  std::array<double, kChunkSize> x{}, y{}, z{};
  std::array<float, kChunkSize> footprint{};

  PointBatch batch() const {
    return {count, x.data(), y.data(), z.data(), nullptr, footprint.data()};
  }
  glm::dvec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
};

/// Values and object-space gradients of one noise over a chunk.
struct NoiseChunk {
  std::array<float, kChunkSize> value{}, dx{}, dy{}, dz{};

  glm::vec3 gradient(std::size_t i) const { return {dx[i], dy[i], dz[i]}; }
};

/// Evaluates the 3D `noise` (band-limited by the footprints) over `points`.
void evaluate_noise(const Noise& noise, const PointChunk& points, NoiseChunk& out);

/// Base of the pattern fields: chunking, generator name, parameters, height bound.
class SolidField : public core::Field {
 public:
  /// `pattern` e.g. "marble"; `parameters` the manifest JSON; `amplitude` > 0 object units.
  /// `tile_period` > 0: x and y are wrapped into [0, tile_period) before evaluate_chunk, so a
  /// pattern that is periodic in theory gives the same bits at p and p + period.
  SolidField(std::string pattern, nlohmann::json parameters, float amplitude, double tile_period);

  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const final;
  float height_amplitude() const final { return amplitude_; }
  std::string generator() const final { return "solid:" + pattern_; }
  nlohmann::json parameters() const final { return parameters_; }

 protected:
  /// Fills out[0 .. points.count) for the chunk's points.
  virtual void evaluate_chunk(const PointChunk& points, std::span<core::FieldSample> out) const = 0;

  float amplitude() const noexcept { return amplitude_; }

 private:
  std::string pattern_;
  nlohmann::json parameters_;
  float amplitude_;
  double tile_period_;
};

}  // namespace texgen::procedural::solid_impl
