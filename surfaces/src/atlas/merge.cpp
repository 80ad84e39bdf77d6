#include "atlas/merge.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <utility>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "atlas/flatten.hpp"

namespace texgen::surfaces::detail {

namespace {

// Rounds of parallel merge attempts at most (each round usually merges a good share of the
// charts; the last rounds only finish off a few).
constexpr int kMaxRounds = 48;
// Pairs whose shared seam is below this share of the smaller chart's seam are not tried.
constexpr double kMinScore = 0.02;
// A merged chart holds at most this share of the mesh's area: measured on the shared meshes
// (1024^2, 2 texels of padding), larger charts pack worse (0.42 instead of 0.58 on the bunny
// with no limit; irregular big charts leave holes) and their LSCM solves dominate the time,
// while at 3 % the median seam length already drops by a third.
constexpr double kMaxMergedShare = 0.03;

struct Candidate {
  double score;
  std::uint32_t a, b;  // a < b
};

class Merger {
 public:
  Merger(const AtlasFaces& table, std::vector<ChartLayout> charts, double max_stretch)
      : table_(table),
        max_stretch_(max_stretch),
        charts_(std::move(charts)),
        chart_of_(table.faces.size(), -1),
        alive_(charts_.size(), 1),
        mergeable_(charts_.size(), 1) {
    for (std::size_t c = 0; c < charts_.size(); ++c) {
      for (const std::uint32_t f : charts_[c].faces) {
        chart_of_[f] = static_cast<std::int32_t>(c);
        if (table_.faces[f].degenerate) mergeable_[c] = 0;
      }
    }
  }

  std::vector<ChartLayout> run(std::size_t& merges) {
    for (int round = 0; round < kMaxRounds; ++round) {
      const std::vector<Candidate> chosen = choose_pairs();
      if (chosen.empty()) break;
      std::vector<ChartLayout> merged(chosen.size());
      std::vector<char> valid(chosen.size(), 0);
      tbb::parallel_for(std::size_t{0}, chosen.size(), [&](std::size_t i) {
        ChartFaces faces = charts_[chosen[i].a].faces;
        const ChartFaces& other = charts_[chosen[i].b].faces;
        faces.insert(faces.end(), other.begin(), other.end());
        std::sort(faces.begin(), faces.end());
        merged[i] = make_chart_layout(table_, faces);
        valid[i] = flatten_chart(table_, merged[i], max_stretch_) ? 1 : 0;
      });
      for (std::size_t i = 0; i < chosen.size(); ++i) {
        const auto [score, a, b] = chosen[i];
        if (!valid[i]) {
          failed_.insert({a, b});
          continue;
        }
        for (const std::uint32_t f : charts_[b].faces) chart_of_[f] = static_cast<std::int32_t>(a);
        charts_[a] = std::move(merged[i]);
        charts_[b] = ChartLayout{};
        alive_[b] = 0;
        ++merges;
      }
    }
    std::vector<ChartLayout> out;
    for (std::size_t c = 0; c < charts_.size(); ++c) {
      if (alive_[c]) out.push_back(std::move(charts_[c]));
    }
    return out;
  }

 private:
  // The candidate pairs of this round, best first, at most one per chart.
  std::vector<Candidate> choose_pairs() const {
    std::vector<double> seam(charts_.size(), 0.0);
    std::vector<double> area(charts_.size(), 0.0);
    double total_area = 0.0;
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> shared;  // weighted by flatness
    for (std::uint32_t f = 0; f < table_.faces.size(); ++f) {
      const std::int32_t a = chart_of_[f];
      if (a < 0) continue;
      const AtlasFace& face = table_.faces[f];
      area[static_cast<std::size_t>(a)] += face.area;
      total_area += face.area;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::int32_t g = face.neighbour[k];
        if (g == kNoFace) continue;
        const std::int32_t b = chart_of_[static_cast<std::uint32_t>(g)];
        if (b == a) continue;
        seam[static_cast<std::size_t>(a)] += face.edge_length[k];
        if (b < a) continue;  // counted once, from the lower chart's side
        const double flat = std::max(
            0.0, glm::dot(face.normal, table_.faces[static_cast<std::uint32_t>(g)].normal));
        shared[{static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)}] +=
            face.edge_length[k] * flat;
      }
    }
    std::vector<Candidate> candidates;
    for (const auto& [pair, length] : shared) {
      const auto [a, b] = pair;
      if (!mergeable_[a] || !mergeable_[b] || failed_.count(pair)) continue;
      if (area[a] + area[b] > kMaxMergedShare * total_area) continue;
      const double smaller = std::min(seam[a], seam[b]);
      const double score = smaller > 0.0 ? length / smaller : 0.0;
      if (score >= kMinScore) candidates.push_back({score, a, b});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      if (x.score != y.score) return x.score > y.score;
      return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
    std::vector<char> taken(charts_.size(), 0);
    std::vector<Candidate> chosen;
    for (const Candidate& c : candidates) {
      if (taken[c.a] || taken[c.b]) continue;
      taken[c.a] = taken[c.b] = 1;
      chosen.push_back(c);
    }
    return chosen;
  }

  const AtlasFaces& table_;
  double max_stretch_;
  std::vector<ChartLayout> charts_;
  std::vector<std::int32_t> chart_of_;
  std::vector<char> alive_;
  std::vector<char> mergeable_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> failed_;
};

}  // namespace

std::vector<ChartLayout> merge_charts(const AtlasFaces& table, std::vector<ChartLayout> charts,
                                      double max_stretch, std::size_t& merges) {
  return Merger(table, std::move(charts), max_stretch).run(merges);
}

}  // namespace texgen::surfaces::detail
