#include "quality/patch_tree.hpp"

#include <algorithm>
#include <limits>

#include "quality/duplicate_patches.hpp"

namespace texgen::synthesis::detail {
namespace {

/// Points per leaf at most. Large: bounding a block of candidates in a few SIMD passes costs
/// less than a node visit, so shallow trees with long leaves search fastest (measured on
/// 128^2 -> 256^2 cases: leaves of 12 took 1.5x the time of leaves of 128, 192 no less).
constexpr int kLeafSize = 128;
constexpr int kLead = PatchTree::kLeadDims;
constexpr int kBox = PatchTree::kBoxDims;
constexpr int kLanes = PatchTree::kBlock;
/// Coordinate of padding slots: their bound (~1e36) loses to any finite best.
constexpr float kFarAway = 1e18f;

struct Builder {
  PatchTree& tree;
  const std::vector<float>& coords;           // patch order
  std::vector<int>& order;                    // patch indices, permuted into tree order
  std::vector<std::pair<int, int>> leaves{};  // (begin, end) in `order`, per leaf node

  float coord(int patch, int d) const {
    return coords[static_cast<size_t>(patch) * static_cast<size_t>(tree.dims) +
                  static_cast<size_t>(d)];
  }

  int build(int begin, int end) {
    const int node = static_cast<int>(tree.nodes.size());
    tree.nodes.push_back({begin, end, -1, -1});
    const size_t box = static_cast<size_t>(node) * kBox;
    tree.box_low.resize(box + kBox, std::numeric_limits<float>::max());
    tree.box_high.resize(box + kBox, std::numeric_limits<float>::lowest());
    for (int i = begin; i < end; ++i) {
      for (int d = 0; d < kBox; ++d) {
        const float v = coord(order[static_cast<size_t>(i)], d);
        float& low = tree.box_low[box + static_cast<size_t>(d)];
        float& high = tree.box_high[box + static_cast<size_t>(d)];
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
    int split = 0;
    float widest = -1.0f;
    for (int d = 0; d < kBox; ++d) {
      const float width =
          tree.box_high[box + static_cast<size_t>(d)] - tree.box_low[box + static_cast<size_t>(d)];
      if (width > widest) {
        widest = width;
        split = d;
      }
    }
    // A leaf when small, or when its points are alike in the leading coordinates.
    if (end - begin <= kLeafSize || !(widest > 0.0f)) {
      leaves.push_back({begin, end});
      return node;
    }
    const int middle = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                     [&](int a, int b) {
                       const float va = coord(a, split), vb = coord(b, split);
                       return va != vb ? va < vb : a < b;
                     });
    const int left = build(begin, middle);
    const int right = build(middle, end);
    tree.nodes[static_cast<size_t>(node)].left = left;
    tree.nodes[static_cast<size_t>(node)].right = right;
    return node;
  }
};

}  // namespace

PatchTree build_patch_tree(const PatchImage& image, const std::vector<float>& coords, int dims) {
  PatchTree tree;
  tree.dims = dims;
  tree.lowest = lowest_duplicates(image);
  std::vector<int> order;
  for (int i = 0; i < image.count(); ++i) {
    if (tree.lowest[static_cast<size_t>(i)] == i) order.push_back(i);
  }
  Builder builder{tree, coords, order};
  builder.build(0, static_cast<int>(order.size()));

  // Slots: each leaf's points (leaves in node order, which is depth-first, left first),
  // padded to a multiple of kBlock; inner nodes span their leaves' slots.
  int slots = 0;
  for (const auto& [begin, end] : builder.leaves)
    slots += (end - begin + kLanes - 1) / kLanes * kLanes;
  const int rest_dims = dims - kLead;
  tree.patch.assign(static_cast<size_t>(slots), -1);
  tree.lead.assign(static_cast<size_t>(slots) * kLead, kFarAway);
  tree.rest.assign(static_cast<size_t>(slots) * static_cast<size_t>(rest_dims), kFarAway);
  size_t leaf = 0;
  int slot = 0;
  for (size_t n = 0; n < tree.nodes.size(); ++n) {
    PatchTree::Node& node = tree.nodes[n];
    if (node.left >= 0) continue;
    const auto [begin, end] = builder.leaves[leaf++];
    for (int i = begin; i < end; ++i, ++slot) {
      const int p = order[static_cast<size_t>(i)];
      const float* c = &coords[static_cast<size_t>(p) * static_cast<size_t>(dims)];
      tree.patch[static_cast<size_t>(slot)] = p;
      const size_t block = static_cast<size_t>(slot / kLanes) * kLanes * kLead;
      for (int d = 0; d < kLead; ++d) {
        tree.lead[block + static_cast<size_t>(d) * kLanes + static_cast<size_t>(slot % kLanes)] =
            c[d];
      }
      std::copy_n(c + kLead, rest_dims,
                  &tree.rest[static_cast<size_t>(slot) * static_cast<size_t>(rest_dims)]);
    }
    node.begin = slot - (end - begin);
    slot = (slot + kLanes - 1) / kLanes * kLanes;
    node.end = slot;
  }
  // Inner nodes: from their children (children come after their parent in `nodes`).
  for (size_t n = tree.nodes.size(); n-- > 0;) {
    PatchTree::Node& node = tree.nodes[n];
    if (node.left < 0) continue;
    node.begin = tree.nodes[static_cast<size_t>(node.left)].begin;
    node.end = tree.nodes[static_cast<size_t>(node.right)].end;
  }
  return tree;
}

}  // namespace texgen::synthesis::detail
