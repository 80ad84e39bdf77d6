#include "displacement/refiner.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"

namespace texgen::surfaces::detail {

namespace {
constexpr int kMaxLatticeSteps = 256;  // caps the samples of a huge triangle at ~33k
}  // namespace

Refiner::Refiner(std::vector<RefineVertex> vertices, std::vector<RefineTriangle> triangles,
                 const DisplacementSampler& map, const RefineLimits& limits)
    : vertices_(std::move(vertices)),
      triangles_(std::move(triangles)),
      map_(map),
      limits_(limits),
      refined_origins_(triangles_.size(), false) {
  edges_.reserve(3 * triangles_.size());
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    for (int k = 0; k < 3; ++k) add_edge_face(edge_of(t, k), t);
    enqueue(t);
  }
}

std::uint64_t Refiner::edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

std::uint64_t Refiner::edge_of(std::uint32_t t, int k) const {
  const auto& v = triangles_[t].v;
  return edge_key(v[static_cast<std::size_t>(k)], v[static_cast<std::size_t>((k + 1) % 3)]);
}

double Refiner::squared_length(std::uint64_t key) const {
  const glm::dvec3 d = vertices_[static_cast<std::uint32_t>(key >> 32)].position -
                       vertices_[static_cast<std::uint32_t>(key & 0xffffffffu)].position;
  return glm::dot(d, d);
}

bool Refiner::longer(std::uint64_t a, std::uint64_t b) const {
  const double la = squared_length(a);
  const double lb = squared_length(b);
  return la != lb ? la > lb : a > b;
}

int Refiner::longest_edge(std::uint32_t t) const {
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (longer(edge_of(t, k), edge_of(t, best))) best = k;
  }
  return best;
}

std::int64_t Refiner::other_face(std::uint64_t key, std::uint32_t t) const {
  const EdgeFaces& faces = edges_.at(key);
  return faces.t[0] == static_cast<std::int64_t>(t) ? faces.t[1] : faces.t[0];
}

void Refiner::add_edge_face(std::uint64_t key, std::uint32_t t) {
  EdgeFaces& faces = edges_[key];
  if (faces.t[0] < 0) {
    faces.t[0] = t;
  } else if (faces.t[1] < 0) {
    faces.t[1] = t;
  } else {
    throw core::Error("displaced mesh", "an edge has more than two faces: repair the mesh first");
  }
}

void Refiner::replace_edge_face(std::uint64_t key, std::uint32_t from, std::uint32_t to) {
  EdgeFaces& faces = edges_.at(key);
  (faces.t[0] == static_cast<std::int64_t>(from) ? faces.t[0] : faces.t[1]) = to;
}

void Refiner::enqueue(std::uint32_t t) {
  triangles_[t].dirty = true;
  if (triangles_[t].queued) return;
  triangles_[t].queued = true;
  queue_.push_back(t);
}

double Refiner::deviation(std::uint32_t t) {
  RefineTriangle& tri = triangles_[t];
  if (!tri.dirty) return tri.deviation;
  const std::array<glm::dvec2, 3>& uv = tri.uv;
  double span = 0.0;  // longest edge in texels along either axis
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 d =
        uv[static_cast<std::size_t>((k + 1) % 3)] - uv[static_cast<std::size_t>(k)];
    span = std::max({span, std::abs(d.x) * map_.width(), std::abs(d.y) * map_.height()});
  }
  const int n = static_cast<int>(std::clamp(std::ceil(span), 2.0, double{kMaxLatticeSteps}));
  const double s0 = map_.sample(uv[0]), s1 = map_.sample(uv[1]), s2 = map_.sample(uv[2]);
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const double b1 = static_cast<double>(i) / n;
      const double b2 = static_cast<double>(j) / n;
      const double b0 = 1.0 - b1 - b2;
      const glm::dvec2 p = uv[0] * b0 + uv[1] * b1 + uv[2] * b2;
      const double linear = s0 * b0 + s1 * b1 + s2 * b2;
      worst = std::max(worst, std::abs(map_.sample(p) - linear));
    }
  }
  tri.deviation = worst;
  tri.dirty = false;
  return worst;
}

bool Refiner::needs_split(std::uint32_t t) {
  const double longest = std::sqrt(squared_length(edge_of(t, longest_edge(t))));
  return longest > limits_.target_edge_length && deviation(t) > limits_.tolerance;
}

void Refiner::run() {
  while (!queue_.empty()) {
    const std::uint32_t t = queue_.front();
    queue_.pop_front();
    triangles_[t].queued = false;
    if (!needs_split(t)) continue;
    if (triangles_.size() + 4 > limits_.max_triangles) {
      budget_reached_ = true;
      return;
    }
    bisect(t);
  }
}

// LEPP: walk to the terminal edge (longest for both its faces), split it, and repeat until
// the starting triangle's own longest edge was split.
void Refiner::bisect(std::uint32_t start) {
  std::vector<std::uint32_t> path{start};
  while (!path.empty()) {
    const std::uint32_t t = path.back();
    const std::uint64_t key = edge_of(t, longest_edge(t));
    const std::int64_t neighbour = other_face(key, t);
    if (neighbour >= 0 && edge_of(static_cast<std::uint32_t>(neighbour),
                                  longest_edge(static_cast<std::uint32_t>(neighbour))) != key) {
      path.push_back(static_cast<std::uint32_t>(neighbour));
      continue;
    }
    split_edge(key);
    ++(path.size() == 1 ? criterion_splits_ : conformity_splits_);
    path.pop_back();
  }
}

void Refiner::split_edge(std::uint64_t key) {
  const auto a = static_cast<std::uint32_t>(key >> 32);
  const auto b = static_cast<std::uint32_t>(key & 0xffffffffu);
  const EdgeFaces faces = edges_.at(key);
  RefineVertex mid;
  mid.position = (vertices_[a].position + vertices_[b].position) * 0.5;
  const glm::dvec3 n = vertices_[a].normal + vertices_[b].normal;
  const double length = glm::length(n);
  mid.normal = length > 1e-12 ? n / length : vertices_[a].normal;
  const auto m = static_cast<std::uint32_t>(vertices_.size());
  vertices_.push_back(mid);
  edges_.erase(key);
  for (const std::int64_t t : faces.t) {
    if (t >= 0) split_face(static_cast<std::uint32_t>(t), a, b, m);
  }
}

// Triangle (p, q, c) with edge p -> q = {a, b} becomes (p, m, c) in place plus (m, q, c).
void Refiner::split_face(std::uint32_t t, std::uint32_t a, std::uint32_t b, std::uint32_t m) {
  RefineTriangle& tri = triangles_[t];
  std::size_t k = 0;
  while (edge_key(tri.v[k], tri.v[(k + 1) % 3]) != edge_key(a, b)) ++k;
  const std::size_t k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  const std::uint32_t p = tri.v[k], q = tri.v[k1], c = tri.v[k2];
  const glm::dvec2 uv_m = (tri.uv[k] + tri.uv[k1]) * 0.5;

  RefineTriangle second;
  second.v = {m, q, c};
  second.uv = {uv_m, tri.uv[k1], tri.uv[k2]};
  second.origin = tri.origin;
  const auto s = static_cast<std::uint32_t>(triangles_.size());
  tri.v[k1] = m;
  tri.uv[k1] = uv_m;
  refined_origins_[tri.origin] = true;
  triangles_.push_back(second);  // invalidates `tri`

  replace_edge_face(edge_key(q, c), t, s);
  add_edge_face(edge_key(p, m), t);
  add_edge_face(edge_key(m, q), s);
  add_edge_face(edge_key(m, c), t);
  add_edge_face(edge_key(m, c), s);
  enqueue(t);
  enqueue(s);
}

}  // namespace texgen::surfaces::detail
