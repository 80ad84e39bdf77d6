#include "atlas/charts.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include <glm/geometric.hpp>

#include "atlas/local_index.hpp"

namespace texgen::surfaces::detail {

namespace {

// Weights of the growth cost terms (normal deviation is scaled to 1 at the limit).
constexpr double kBoundaryWeight = 0.5;  // (new boundary - removed boundary) / perimeter
constexpr double kDistanceWeight = 0.5;  // distance from the chart centre / chart radius

struct Candidate {
  double cost;
  std::uint32_t face;
  std::uint32_t stamp;
};

// Cheapest first; ties by smaller face index, so the order never depends on heap details.
struct CostlierThan {
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.cost != b.cost) return a.cost > b.cost;
    return a.face > b.face;
  }
};

using CandidateQueue = std::priority_queue<Candidate, std::vector<Candidate>, CostlierThan>;

bool growable(const AtlasFace& face) {
  return face.present && !face.degenerate;
}

class ChartGrower {
 public:
  ChartGrower(const AtlasFaces& table, double max_deviation_rad)
      : table_(table),
        cos_limit_(std::cos(max_deviation_rad)),
        chart_of_(table.faces.size(), -1),
        stamp_(table.faces.size(), 0) {}

  std::vector<ChartFaces> run() {
    std::vector<ChartFaces> charts;
    std::size_t scan = 0;
    while (true) {
      std::int32_t seed = kNoFace;
      while (!seeds_.empty() && seed == kNoFace) {
        const std::uint32_t f = seeds_.front();
        seeds_.pop_front();
        if (chart_of_[f] < 0) seed = static_cast<std::int32_t>(f);
      }
      while (seed == kNoFace && scan < table_.faces.size()) {
        if (growable(table_.faces[scan]) && chart_of_[scan] < 0) {
          seed = static_cast<std::int32_t>(scan);
        }
        ++scan;
      }
      if (seed == kNoFace) break;
      charts.push_back(
          grow(static_cast<std::uint32_t>(seed), static_cast<std::int32_t>(charts.size())));
    }
    return charts;
  }

 private:
  ChartFaces grow(std::uint32_t seed, std::int32_t chart) {
    chart_ = chart;
    faces_.clear();
    normal_sum_ = glm::dvec3(0.0);
    centroid_sum_ = glm::dvec3(0.0);
    area_ = 0.0;
    queue_ = CandidateQueue();
    add(seed);
    std::vector<std::uint32_t> refused;
    while (!queue_.empty()) {
      const Candidate c = queue_.top();
      queue_.pop();
      if (chart_of_[c.face] >= 0 || c.stamp != stamp_[c.face]) continue;
      const glm::dvec3 mean = glm::normalize(normal_sum_);
      if (glm::dot(table_.faces[c.face].normal, mean) < cos_limit_) {
        refused.push_back(c.face);
        continue;
      }
      add(c.face);
    }
    for (const std::uint32_t f : refused) seeds_.push_back(f);
    std::sort(faces_.begin(), faces_.end());
    return faces_;
  }

  void add(std::uint32_t f) {
    const AtlasFace& face = table_.faces[f];
    chart_of_[f] = chart_;
    faces_.push_back(f);
    normal_sum_ += face.normal * face.area;
    centroid_sum_ += face.centroid * face.area;
    area_ += face.area;
    for (const std::int32_t g : face.neighbour) {
      if (g == kNoFace) continue;
      const auto gi = static_cast<std::uint32_t>(g);
      if (chart_of_[gi] >= 0 || !growable(table_.faces[gi])) continue;
      queue_.push({cost(gi), gi, ++stamp_[gi]});
    }
  }

  double cost(std::uint32_t f) const {
    const AtlasFace& face = table_.faces[f];
    const glm::dvec3 mean = glm::normalize(normal_sum_);
    const double deviation = (1.0 - glm::dot(face.normal, mean)) / std::max(1.0 - cos_limit_, 1e-9);
    double perimeter = 0.0;
    double shared = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      perimeter += face.edge_length[k];
      const std::int32_t g = face.neighbour[k];
      if (g != kNoFace && chart_of_[static_cast<std::uint32_t>(g)] == chart_) {
        shared += face.edge_length[k];
      }
    }
    const double boundary = perimeter > 0.0 ? (perimeter - 2.0 * shared) / perimeter : 0.0;
    const glm::dvec3 centre = centroid_sum_ / area_;
    const double radius = std::sqrt(area_ / std::numbers::pi);
    const double distance = radius > 0.0 ? glm::length(face.centroid - centre) / radius : 0.0;
    return deviation + kBoundaryWeight * boundary + kDistanceWeight * distance;
  }

  const AtlasFaces& table_;
  double cos_limit_;
  std::vector<std::int32_t> chart_of_;
  std::vector<std::uint32_t> stamp_;
  std::deque<std::uint32_t> seeds_;
  std::int32_t chart_ = -1;
  ChartFaces faces_;
  glm::dvec3 normal_sum_{0.0};
  glm::dvec3 centroid_sum_{0.0};
  double area_ = 0.0;
  CandidateQueue queue_;
};

// Index (into `faces`) of the face whose centroid is farthest from `from`; first on ties.
std::size_t farthest_face(const AtlasFaces& table, const ChartFaces& faces,
                          const glm::dvec3& from) {
  std::size_t best = 0;
  double best_distance = -1.0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const glm::dvec3 d = table.faces[faces[i]].centroid - from;
    const double distance = glm::dot(d, d);
    if (distance > best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

}  // namespace

std::vector<ChartFaces> grow_charts(const AtlasFaces& table, double max_normal_deviation_rad) {
  return ChartGrower(table, max_normal_deviation_rad).run();
}

std::vector<ChartFaces> connected_parts(const AtlasFaces& table, const ChartFaces& faces) {
  const LocalIndex local(table, faces);
  ChartFaces sorted = faces;
  std::sort(sorted.begin(), sorted.end());
  std::vector<bool> seen(faces.size(), false);
  std::vector<ChartFaces> parts;
  std::vector<std::uint32_t> stack;
  for (const std::uint32_t start : sorted) {
    if (seen[static_cast<std::size_t>(local[start])]) continue;
    ChartFaces part;
    stack.assign(1, start);
    seen[static_cast<std::size_t>(local[start])] = true;
    while (!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      part.push_back(f);
      for (const std::int32_t g : table.faces[f].neighbour) {
        if (g == kNoFace) continue;
        const std::int32_t l = local[static_cast<std::uint32_t>(g)];
        if (l < 0 || seen[static_cast<std::size_t>(l)]) continue;
        seen[static_cast<std::size_t>(l)] = true;
        stack.push_back(static_cast<std::uint32_t>(g));
      }
    }
    std::sort(part.begin(), part.end());
    parts.push_back(std::move(part));
  }
  return parts;
}

namespace {

// Labels (0 or 1, -1 when unreached) of the chart's faces: the nearer of two far-apart seed
// faces, along the surface.
std::vector<int> nearer_seed(const AtlasFaces& table, const ChartFaces& chart) {
  const LocalIndex local(table, chart);
  const std::size_t a = farthest_face(table, chart, table.faces[chart[0]].centroid);
  const std::size_t b = farthest_face(table, chart, table.faces[chart[a]].centroid);
  // Two-source Dijkstra over face adjacency, distances between centroids.
  constexpr double kUnreached = std::numeric_limits<double>::infinity();
  std::vector<double> distance(chart.size(), kUnreached);
  std::vector<int> label(chart.size(), -1);
  using Entry = std::pair<double, std::uint32_t>;  // (distance, local index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  const std::array<std::size_t, 2> seeds{a, b == a ? (a + 1) % chart.size() : b};
  for (int s = 0; s < 2; ++s) {
    const std::size_t i = seeds[static_cast<std::size_t>(s)];
    distance[i] = 0.0;
    label[i] = s;
    queue.push({0.0, static_cast<std::uint32_t>(i)});
  }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    const AtlasFace& face = table.faces[chart[i]];
    for (const std::int32_t g : face.neighbour) {
      if (g == kNoFace) continue;
      const std::int32_t l = local[static_cast<std::uint32_t>(g)];
      if (l < 0) continue;
      const auto j = static_cast<std::size_t>(l);
      const double step = glm::length(table.faces[chart[j]].centroid - face.centroid);
      if (d + step < distance[j]) {
        distance[j] = d + step;
        label[j] = label[i];
        queue.push({distance[j], static_cast<std::uint32_t>(j)});
      }
    }
  }
  return label;
}

}  // namespace

std::vector<ChartFaces> split_chart(const AtlasFaces& table, const ChartFaces& chart) {
  if (chart.size() < 2) return {chart};
  const std::vector<int> label = nearer_seed(table, chart);
  std::array<ChartFaces, 2> halves;
  for (std::size_t i = 0; i < chart.size(); ++i) {
    // Unreached faces (not connected to either seed) go with the first half and are
    // separated again below.
    halves[label[i] == 1 ? 1 : 0].push_back(chart[i]);
  }
  std::vector<ChartFaces> parts;
  for (const ChartFaces& half : halves) {
    for (ChartFaces& part : connected_parts(table, half)) parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace texgen::surfaces::detail
