#pragma once
// Helpers shared by the noise tests: spec catalogues, batch evaluation, bit comparison.

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "texgen/procedural/noise.hpp"

namespace texgen::procedural::testing {

/// Every basis/dimension combination (cellular with each metric and feature).
inline std::vector<BasisParams> all_bases() {
  std::vector<BasisParams> out;
  auto add = [&](Basis kind, int dims) {
    BasisParams b;
    b.kind = kind;
    b.dimensions = dims;
    b.seed = 0x1234567890ABCDEFull;
    out.push_back(b);
  };
  for (int d = 2; d <= 4; ++d) add(Basis::gradient, d);
  for (int d = 2; d <= 3; ++d) add(Basis::simplex, d);
  for (int d = 2; d <= 3; ++d) add(Basis::value, d);
  for (int d = 2; d <= 3; ++d) {
    for (auto m : {CellDistance::euclidean, CellDistance::manhattan, CellDistance::chebyshev}) {
      for (auto f : {CellFeature::f1, CellFeature::f2, CellFeature::f2_minus_f1}) {
        add(Basis::cellular, d);
        out.back().distance = m;
        out.back().feature = f;
        out.back().jitter = 0.9f;
      }
    }
  }
  return out;
}

inline std::string describe(const BasisParams& b) {
  static const char* kinds[] = {"gradient", "simplex", "value", "cellular"};
  std::string s = std::string(kinds[static_cast<int>(b.kind)]) + std::to_string(b.dimensions) + "D";
  if (b.kind == Basis::cellular) {
    s += " metric " + std::to_string(static_cast<int>(b.distance)) + " feature " +
         std::to_string(static_cast<int>(b.feature));
  }
  return s;
}

/// Structure-of-arrays points plus the outputs of one batch evaluation.
struct BatchResult {
  std::vector<float> value;
  std::vector<float> gradient[4];
};

struct Points {
  std::vector<double> axis[4];
  std::vector<float> footprint;
  std::size_t size() const { return axis[0].size(); }
  PointBatch batch(std::size_t first = 0, std::size_t count = ~std::size_t{0}) const {
    PointBatch b;
    b.count = std::min(count, size() - first);
    b.x = axis[0].data() + first;
    b.y = axis[1].data() + first;
    b.z = axis[2].data() + first;
    b.w = axis[3].data() + first;
    b.footprint = footprint.empty() ? nullptr : footprint.data() + first;
    return b;
  }
};

inline Points random_points(std::size_t n, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Points p;
  for (auto& a : p.axis) {
    a.resize(n);
    for (auto& v : a) v = u(rng);
  }
  return p;
}

inline BatchResult run_batch(const NoiseSpec& spec, const PointBatch& points, bool gradient) {
  BatchResult r;
  r.value.assign(points.count, -7.0f);
  SampleBatch out;
  out.value = r.value.data();
  if (gradient) {
    for (int a = 0; a < 4; ++a) {
      r.gradient[a].assign(points.count, -7.0f);
      out.gradient[static_cast<std::size_t>(a)] = r.gradient[a].data();
    }
  }
  evaluate(spec, points, out);
  return r;
}

inline std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

/// FNV-1a over the bit patterns of floats.
inline std::uint64_t fnv1a(const std::vector<float>& values) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (float v : values) {
    const std::uint32_t b = bits(v);
    for (int i = 0; i < 4; ++i) {
      h ^= (b >> (8 * i)) & 0xFFu;
      h *= 0x100000001B3ull;
    }
  }
  return h;
}

}  // namespace texgen::procedural::testing
