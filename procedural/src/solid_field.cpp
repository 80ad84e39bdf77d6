// SolidField: splits spans of samples into chunks for the noise batch API.

#include "solid_field.h"

#include <algorithm>

#include "solid_tiling.h"
#include "texgen/core/error.hpp"

namespace texgen::procedural::solid_impl {

void evaluate_noise(const Noise& noise, const PointChunk& points, NoiseChunk& out) {
  SampleBatch batch;
  batch.value = out.value.data();
  batch.gradient = {out.dx.data(), out.dy.data(), out.dz.data(), nullptr};
  noise.evaluate(points.batch(), batch);
}

SolidField::SolidField(std::string pattern, nlohmann::json parameters, float amplitude,
                       double tile_period)
    : pattern_(std::move(pattern)),
      parameters_(std::move(parameters)),
      amplitude_(amplitude),
      tile_period_(tile_period) {}

void SolidField::evaluate(std::span<const core::SurfaceSample> samples,
                          std::span<core::FieldSample> out) const {
  if (samples.size() != out.size()) {
    throw core::Error(generator() + " evaluate", "got " + std::to_string(samples.size()) +
                                                     " samples but room for " +
                                                     std::to_string(out.size()) + " results");
  }
  const bool tiled = tile_period_ > 0.0;
  PointChunk chunk;
  for (std::size_t begin = 0; begin < samples.size(); begin += kChunkSize) {
    chunk.count = std::min(kChunkSize, samples.size() - begin);
    for (std::size_t i = 0; i < chunk.count; ++i) {
      const core::SurfaceSample& sample = samples[begin + i];
      chunk.x[i] = tiled ? wrap_to_period(sample.position.x, tile_period_) : sample.position.x;
      chunk.y[i] = tiled ? wrap_to_period(sample.position.y, tile_period_) : sample.position.y;
      chunk.z[i] = sample.position.z;
      chunk.footprint[i] = sample.footprint > 0.0f ? sample.footprint : 0.0f;  // NaN -> 0
    }
    evaluate_chunk(chunk, out.subspan(begin, chunk.count));
  }
}

}  // namespace texgen::procedural::solid_impl
