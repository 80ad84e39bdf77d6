// The public noise API: validates and plans a NoiseSpec, then calls the basis family's
// runtime-dispatched kernels.

#include "noise_targets.h"  // must precede hwy includes

#include <bit>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "hwy/targets.h"
#include "noise_kernels.h"
#include "noise_plan.h"
#include "texgen/procedural/noise.hpp"

namespace texgen::procedural {
namespace {

detail::BatchKernel batch_kernel(Basis basis) {
  switch (basis) {
    case Basis::gradient:
      return detail::gradient_batch;
    case Basis::simplex:
      return detail::simplex_batch;
    case Basis::value:
      return detail::value_batch;
    case Basis::cellular:
      return detail::cellular_batch;
  }
  return detail::gradient_batch;
}

detail::PointKernelFn point_kernel(Basis basis) {
  switch (basis) {
    case Basis::gradient:
      return detail::gradient_point;
    case Basis::simplex:
      return detail::simplex_point;
    case Basis::value:
      return detail::value_point;
    case Basis::cellular:
      return detail::cellular_point;
  }
  return detail::gradient_point;
}

template <class T>
bool same_bits(T a, T b) {
  if constexpr (sizeof(T) == 8) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  } else {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
  }
}

// A new field in NoiseSpec must be compared in same_spec() too, or the plan cache would hand
// out a stale plan: this assertion fails when the layout changes.
static_assert(sizeof(NoiseSpec) == 112, "NoiseSpec changed: update same_spec()");

/// Whether a and b define the same noise, bit for bit (so 0.0 and -0.0, which may plan
/// differently, are different specs).
bool same_spec(const NoiseSpec& a, const NoiseSpec& b) {
  const BasisParams& p = a.basis;
  const BasisParams& q = b.basis;
  const FractalParams& f = a.fractal;
  const FractalParams& g = b.fractal;
  return p.kind == q.kind && p.dimensions == q.dimensions && p.seed == q.seed &&
         p.period == q.period && p.distance == q.distance && p.feature == q.feature &&
         same_bits(p.jitter, q.jitter) && f.kind == g.kind && same_bits(f.frequency, g.frequency) &&
         same_bits(f.octaves, g.octaves) && same_bits(f.lacunarity, g.lacunarity) &&
         same_bits(f.gain, g.gain) && same_bits(f.ridge_offset, g.ridge_offset) &&
         same_bits(a.warp.amplitude, b.warp.amplitude) &&
         same_bits(a.warp.frequency, b.warp.frequency) && same_bits(a.warp.octaves, b.warp.octaves);
}

/// The free functions plan their spec once per thread and reuse the plan while callers pass
/// the same spec (the usual loop over batches), instead of validating and planning per call.
const Noise& planned(const NoiseSpec& spec) {
  thread_local std::unique_ptr<Noise> cached;
  if (!cached || !same_spec(cached->spec(), spec)) {
    cached = std::make_unique<Noise>(spec);  // throws on an invalid spec, keeping the old one
  }
  return *cached;
}

}  // namespace

Noise::Noise(const NoiseSpec& spec)
    : spec_(spec), plan_(std::make_shared<const detail::NoisePlan>(detail::make_plan(spec))) {}

void Noise::evaluate(const PointBatch& points, const SampleBatch& out) const {
  if (points.count == 0) return;
  const double* axes[4] = {points.x, points.y, points.z, points.w};
  for (int a = 0; a < spec_.basis.dimensions; ++a) {
    if (!axes[a]) {
      throw std::invalid_argument("noise batch: coordinate array " + std::string(1, "xyzw"[a]) +
                                  " is null (the noise has " +
                                  std::to_string(spec_.basis.dimensions) + " dimensions)");
    }
  }
  batch_kernel(spec_.basis.kind)(*plan_, points, out);
}

NoiseSample Noise::evaluate(const glm::dvec4& position, float footprint) const {
  const double coordinates[4] = {position.x, position.y, position.z, position.w};
  NoiseSample sample;
  point_kernel(spec_.basis.kind)(*plan_, coordinates, footprint, &sample);
  return sample;
}

void evaluate(const NoiseSpec& spec, const PointBatch& points, const SampleBatch& out) {
  planned(spec).evaluate(points, out);
}

NoiseSample evaluate(const NoiseSpec& spec, const glm::dvec4& position, float footprint) {
  return planned(spec).evaluate(position, footprint);
}

std::string active_simd_target() {
  // The choice HWY_DYNAMIC_DISPATCH makes: the best supported target that was compiled.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  return hwy::TargetName(usable & -usable);
}

}  // namespace texgen::procedural
