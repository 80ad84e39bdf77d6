#include "mesh/vertex_weld.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace texgen::surfaces::detail {

namespace {

struct Key {
  std::array<std::int64_t, 3> v;
  bool operator==(const Key&) const = default;
};

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::int64_t x : k.v) {
      h ^= static_cast<std::uint64_t>(x);
      h *= 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Bit pattern of a coordinate with -0 folded onto +0.
std::int64_t bits(double x) {
  const double folded = x + 0.0;
  std::int64_t out = 0;
  std::memcpy(&out, &folded, sizeof out);
  return out;
}

std::vector<std::uint32_t> weld_exact(std::span<const glm::dvec3> positions) {
  std::vector<std::uint32_t> map(positions.size());
  std::unordered_map<Key, std::uint32_t, KeyHash> first;
  first.reserve(positions.size());
  for (std::uint32_t i = 0; i < positions.size(); ++i) {
    const glm::dvec3& p = positions[i];
    map[i] = i;
    if (!finite(p)) continue;
    const auto [it, inserted] = first.try_emplace(Key{{bits(p.x), bits(p.y), bits(p.z)}}, i);
    if (!inserted) map[i] = it->second;
  }
  return map;
}

std::vector<std::uint32_t> weld_within(std::span<const glm::dvec3> positions, double tolerance) {
  std::vector<std::uint32_t> map(positions.size());
  // Representatives by grid cell of side `tolerance`: any partner lies in the 27 cells around.
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> cells;
  cells.reserve(positions.size());
  const double tolerance2 = tolerance * tolerance;
  for (std::uint32_t i = 0; i < positions.size(); ++i) {
    const glm::dvec3& p = positions[i];
    map[i] = i;
    if (!finite(p)) continue;
    const glm::dvec3 cell = glm::floor(p / tolerance);
    const Key home{{static_cast<std::int64_t>(cell.x), static_cast<std::int64_t>(cell.y),
                    static_cast<std::int64_t>(cell.z)}};
    std::uint32_t best = i;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto found = cells.find(Key{{home.v[0] + dx, home.v[1] + dy, home.v[2] + dz}});
          if (found == cells.end()) continue;
          for (const std::uint32_t r : found->second) {
            const glm::dvec3 d = positions[r] - p;
            if (r < best && glm::dot(d, d) <= tolerance2) best = r;
          }
        }
      }
    }
    if (best == i) {
      cells[home].push_back(i);
    } else {
      map[i] = best;
    }
  }
  return map;
}

}  // namespace

std::vector<std::uint32_t> weld_map(std::span<const glm::dvec3> positions, double tolerance) {
  return tolerance > 0.0 ? weld_within(positions, tolerance) : weld_exact(positions);
}

}  // namespace texgen::surfaces::detail
