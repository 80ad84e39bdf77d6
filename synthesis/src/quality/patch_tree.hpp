#pragma once
/// \file
/// Internal: a k-d tree over the candidate patches' basis coordinates (one point per group
/// of identical patches). Each node keeps the bounding box of its points in the leading
/// kBoxDims coordinates; the squared distance from a query's coordinates to a box is a
/// lower bound for every patch below the node. Leaves store their points' leading kLeadDims
/// coordinates in blocks of kBlock points, lane by lane, so that SIMD passes bound a whole
/// block at once.

#include <vector>

#include "quality/patch_image.hpp"

namespace texgen::synthesis::detail {

struct PatchTree {
  static constexpr int kBoxDims = 4;    ///< leading coordinates the node boxes bound
  static constexpr int kLeadDims = 16;  ///< leading coordinates in the lane blocks
  static constexpr int kBlock = 8;      ///< slots per lane block

  struct Node {
    int begin = 0;  ///< first point slot (a multiple of kBlock in leaves)
    int end = 0;    ///< one past the last slot
    int left = -1;  ///< child node indices; -1 for a leaf
    int right = -1;
  };
  int dims = 0;                          ///< coordinates per point (>= kLeadDims)
  std::vector<Node> nodes;               ///< nodes[0] is the root
  std::vector<float> box_low, box_high;  ///< kBoxDims per node
  /// Per slot: the patch index, or -1 for a slot that pads a leaf to a multiple of kBlock.
  std::vector<int> patch;
  /// Leading coordinates, per block: kLeadDims x kBlock lanes (padding slots: far away).
  std::vector<float> lead;
  std::vector<float> rest;  ///< the other dims - kLeadDims coordinates, slot after slot
  std::vector<int> lowest;  ///< patch index -> lowest index of a patch with the same values
};

/// Builds the tree over the patches of `image` that are the lowest of their duplicates;
/// `coords` holds `dims` coordinates per patch (project_patches).
PatchTree build_patch_tree(const PatchImage& image, const std::vector<float>& coords, int dims);

}  // namespace texgen::synthesis::detail
