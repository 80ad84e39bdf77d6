#include "quality/nearest_patches.hpp"

#include <array>
#include <climits>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::synthesis::detail {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr int kLead = PatchTree::kLeadDims;
constexpr int kBox = PatchTree::kBoxDims;

/// A computed coordinate bound above this proves that a candidate's computed patch distance
/// exceeds `best`. In exact arithmetic the coordinate distance is at most the patch
/// distance (orthonormal projection); in floats the patch distance errs by a relative
/// `relative`, the coordinate difference by `rounding` in length (from the projections) and
/// its computed square by a relative `relative` again.
float prune_threshold(float best, const PatchBasis& basis) {
  if (!(best < kInfinity)) return kInfinity;
  const double radius = std::sqrt(static_cast<double>(best) * (1.0 + basis.relative)) +
                        static_cast<double>(basis.rounding);
  const double threshold = radius * radius * (1.0 + basis.relative);
  return threshold < static_cast<double>(std::numeric_limits<float>::max())
             ? static_cast<float>(threshold)
             : kInfinity;
}

class Search {
 public:
  Search(const PatchImage& queries, const std::vector<float>& query_coords,
         const PatchImage& candidates, const PatchTree& tree, const PatchBasis& basis)
      : queries_(queries),
        query_coords_(query_coords),
        candidates_(candidates),
        tree_(tree),
        basis_(basis),
        rest_dims_(tree.dims - kLead) {}

  /// Nearest candidate of query patch `query`, starting from the guesses (-1: none).
  void run(int query, std::array<int, 3> guesses, int& index, float& distance) {
    q_patch_ = queries_.patch(query);
    q_coords_ = &query_coords_[static_cast<size_t>(query) * static_cast<size_t>(tree_.dims)];
    for (int d = 0; d < kLead; ++d) {
      const float v = q_coords_[d];
      q_lead_[static_cast<size_t>(d)] = Float4{v, v, v, v};
    }
    best_ = kInfinity;
    best_index_ = INT_MAX;
    threshold_ = kInfinity;
    for (const int guess : guesses) {
      if (guess >= 0) consider(tree_.lowest[static_cast<size_t>(guess)]);
    }
    int top = 0;
    stack_[static_cast<size_t>(top++)] = {0, 0.0f};
    while (top > 0) {
      const Entry entry = stack_[static_cast<size_t>(--top)];
      if (entry.bound > threshold_) continue;
      const PatchTree::Node& node = tree_.nodes[static_cast<size_t>(entry.node)];
      if (node.left < 0) {
        scan(node);
        continue;
      }
      const float left = box_bound(node.left), right = box_bound(node.right);
      // Both children pushed (a child out of reach is dropped when popped), the nearer on
      // top so that it is searched first; selects rather than branches.
      const bool left_first = left <= right;
      stack_[static_cast<size_t>(top)] = {left_first ? node.right : node.left,
                                          left_first ? right : left};
      stack_[static_cast<size_t>(top + 1)] = {left_first ? node.left : node.right,
                                              left_first ? left : right};
      top += 2;
    }
    index = best_index_;
    distance = best_;
  }

 private:
  struct Entry {
    int node;
    float bound;
  };

  /// Squared distance from the query's leading coordinates to the node's box.
  float box_bound(int node) const {
    const float* low = &tree_.box_low[static_cast<size_t>(node) * kBox];
    const float* high = &tree_.box_high[static_cast<size_t>(node) * kBox];
    const Float4 zero = {0.0f, 0.0f, 0.0f, 0.0f};
    Float4 acc = zero;
    for (int d = 0; d < kBox; d += 4) {
      const Float4 q = load4(q_coords_ + d);
      const Float4 gap = max4(max4(load4(low + d) - q, q - load4(high + d)), zero);
      acc += gap * gap;
    }
    return horizontal_sum(acc);
  }

  void consider(int patch) {
    if (patch == best_index_) return;
    float d;
    if (patch_beats(q_patch_, queries_.width, candidates_.patch(patch), candidates_.width,
                    queries_.k, best_, patch < best_index_, d)) {
      best_ = d;
      best_index_ = patch;
      threshold_ = prune_threshold(best_, basis_);
    }
  }

  /// Whether the bound `lead` (leading coordinates) plus the other coordinates of `slot`
  /// stays within the threshold.
  bool rest_within(float lead, int slot) const {
    const float* c = &tree_.rest[static_cast<size_t>(slot) * static_cast<size_t>(rest_dims_)];
    const float* q = q_coords_ + kLead;
    Float4 even = {lead, 0.0f, 0.0f, 0.0f}, odd = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int d = 0; d < rest_dims_; d += 8) {
      const Float4 a = load4(q + d) - load4(c + d);
      const Float4 b = load4(q + d + 4) - load4(c + d + 4);
      even += a * a;
      odd += b * b;
      if (horizontal_sum(even + odd) > threshold_) return false;
    }
    return true;
  }

  /// Bounds the candidates of a leaf eight at a time (two 4-lane halves, each with an even
  /// and an odd coordinate accumulator: four independent addition chains).
  void scan(const PatchTree::Node& node) {
    constexpr int kLanes = PatchTree::kBlock;
    static_assert(kLanes == 8 && kLead % 8 == 0);
    const Float4 zero = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int block = node.begin; block < node.end; block += kLanes) {
      const float* lead = &tree_.lead[static_cast<size_t>(block) * kLead];
      const Float4 threshold = {threshold_, threshold_, threshold_, threshold_};
      Float4 even_low = zero, odd_low = zero, even_high = zero, odd_high = zero;
      Float4 low = zero, high = zero;
      Int4 within = {0, 0, 0, 0};
      for (int d = 0; d < kLead;) {  // 8 coordinates, then the next 8 if a lane is within
        for (const int end = d + 8; d < end; d += 2) {
          const float* c = lead + kLanes * d;
          const Float4 a = q_lead_[static_cast<size_t>(d)] - load4(c);
          const Float4 b = q_lead_[static_cast<size_t>(d)] - load4(c + 4);
          const Float4 e = q_lead_[static_cast<size_t>(d + 1)] - load4(c + kLanes);
          const Float4 f = q_lead_[static_cast<size_t>(d + 1)] - load4(c + kLanes + 4);
          even_low += a * a;
          even_high += b * b;
          odd_low += e * e;
          odd_high += f * f;
        }
        low = even_low + odd_low;
        high = even_high + odd_high;
        within = (low <= threshold) | (high <= threshold);
        if (!any_lane(within)) break;
      }
      if (!any_lane(within)) continue;
      for (int lane = 0; lane < kLanes; ++lane) {
        const float bound = lane < 4 ? low[lane] : high[lane - 4];
        if (!(bound <= threshold_)) continue;
        const int slot = block + lane;
        const int patch = tree_.patch[static_cast<size_t>(slot)];
        if (patch >= 0 && rest_within(bound, slot)) consider(patch);
      }
    }
  }

  const PatchImage& queries_;
  const std::vector<float>& query_coords_;
  const PatchImage& candidates_;
  const PatchTree& tree_;
  const PatchBasis& basis_;
  const int rest_dims_;
  const Float4* q_patch_ = nullptr;
  const float* q_coords_ = nullptr;
  std::array<Float4, kLead> q_lead_{};  // each leading coordinate in all four lanes
  float best_ = kInfinity;
  int best_index_ = INT_MAX;
  float threshold_ = kInfinity;
  std::array<Entry, 130> stack_{};  // median splits: depth <= log2(#points) + 1 < 64
};

}  // namespace

NearestPatches nearest_patches(const PatchImage& queries, const std::vector<float>& query_coords,
                               const PatchImage& candidates, const PatchTree& tree,
                               const PatchBasis& basis, const std::vector<int>& hints) {
  NearestPatches out;
  out.index.assign(static_cast<size_t>(queries.count()), -1);
  out.distance.assign(static_cast<size_t>(queries.count()), 0.0f);
  const int columns = queries.columns;
  const int c_columns = candidates.columns, c_rows = candidates.rows;
  // Guesses: the left and upper neighbours' nearest patches, shifted along (the offset of a
  // copied region is constant). Rows of one task run in order, so the upper row is known
  // except on a task's first row; guesses only speed the search, the result is exact.
  tbb::parallel_for(tbb::blocked_range<int>(0, queries.rows),
                    [&](const tbb::blocked_range<int>& range) {
                      Search search(queries, query_coords, candidates, tree, basis);
                      for (int y = range.begin(); y != range.end(); ++y) {
                        for (int x = 0; x < columns; ++x) {
                          const int query = y * columns + x;
                          int left = -1, up = -1;
                          if (x > 0) {
                            const int n = out.index[static_cast<size_t>(query - 1)];
                            left = n % c_columns + 1 < c_columns ? n + 1 : n;
                          }
                          if (y > range.begin()) {
                            const int n = out.index[static_cast<size_t>(query - columns)];
                            up = n / c_columns + 1 < c_rows ? n + c_columns : n;
                          }
                          const int hint = hints.empty() ? -1 : hints[static_cast<size_t>(query)];
                          search.run(query, {hint, left, up}, out.index[static_cast<size_t>(query)],
                                     out.distance[static_cast<size_t>(query)]);
                        }
                      }
                    });
  return out;
}

std::vector<int> reverse_hints(const NearestPatches& field, int count) {
  std::vector<int> hints(static_cast<size_t>(count), -1);
  std::vector<float> least(static_cast<size_t>(count), kInfinity);
  for (size_t q = 0; q < field.index.size(); ++q) {
    const size_t c = static_cast<size_t>(field.index[q]);
    if (hints[c] < 0 || field.distance[q] < least[c]) {
      hints[c] = static_cast<int>(q);
      least[c] = field.distance[q];
    }
  }
  return hints;
}

}  // namespace texgen::synthesis::detail
