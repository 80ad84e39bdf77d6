#pragma once
// Adaptive, conforming refinement of a triangle mesh with per-corner uvs: Rivara's
// longest-edge bisection with longest-edge propagation (LEPP), so every split edge is the
// longest edge of both its triangles, shapes stay bounded and no T-junction appears.

#include <array>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "displacement/map_sampler.hpp"

namespace texgen::surfaces::detail {

struct RefineVertex {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  ///< unit
};

struct RefineTriangle {
  std::array<std::uint32_t, 3> v{};  ///< counter-clockwise; edge k runs v[k] -> v[k+1]
  std::array<glm::dvec2, 3> uv{};    ///< this face's uv at each corner
  std::uint32_t origin = 0;          ///< input triangle it came from
  double deviation = 0.0;            ///< cached map deviation (valid unless dirty)
  bool dirty = true;
  bool queued = false;
};

struct RefineLimits {
  double target_edge_length = 0.0;  ///< object units, > 0
  double tolerance = 0.0;           ///< object units, >= 0
  std::size_t max_triangles = 0;
};

class Refiner {
 public:
  Refiner(std::vector<RefineVertex> vertices, std::vector<RefineTriangle> triangles,
          const DisplacementSampler& map, const RefineLimits& limits);

  /// Splits until no triangle is both longer than the target length and deviating more than
  /// the tolerance, or the budget is reached.
  void run();

  /// The map's largest deviation from linear interpolation inside triangle `t`.
  double deviation(std::uint32_t t);

  const std::vector<RefineVertex>& vertices() const { return vertices_; }
  const std::vector<RefineTriangle>& triangles() const { return triangles_; }
  /// Input triangles that were split (directly or for conformity).
  const std::vector<bool>& refined_origins() const { return refined_origins_; }
  std::size_t criterion_splits() const { return criterion_splits_; }
  std::size_t conformity_splits() const { return conformity_splits_; }
  bool budget_reached() const { return budget_reached_; }

 private:
  struct EdgeFaces {
    std::array<std::int64_t, 2> t{-1, -1};
  };
  static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b);
  std::uint64_t edge_of(std::uint32_t t, int k) const;
  /// Local index of the longest edge (ties broken by the edge key: a strict total order).
  int longest_edge(std::uint32_t t) const;
  double squared_length(std::uint64_t key) const;
  bool longer(std::uint64_t a, std::uint64_t b) const;
  std::int64_t other_face(std::uint64_t key, std::uint32_t t) const;
  bool needs_split(std::uint32_t t);
  void bisect(std::uint32_t t);
  void split_edge(std::uint64_t key);
  void split_face(std::uint32_t t, std::uint32_t a, std::uint32_t b, std::uint32_t m);
  void add_edge_face(std::uint64_t key, std::uint32_t t);
  void replace_edge_face(std::uint64_t key, std::uint32_t from, std::uint32_t to);
  void enqueue(std::uint32_t t);

  std::vector<RefineVertex> vertices_;
  std::vector<RefineTriangle> triangles_;
  const DisplacementSampler& map_;
  RefineLimits limits_;
  std::unordered_map<std::uint64_t, EdgeFaces> edges_;
  std::deque<std::uint32_t> queue_;
  std::vector<bool> refined_origins_;
  std::size_t criterion_splits_ = 0;
  std::size_t conformity_splits_ = 0;
  bool budget_reached_ = false;
};

}  // namespace texgen::surfaces::detail
