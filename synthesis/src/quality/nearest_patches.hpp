#pragma once
/// \file
/// Internal: the exact nearest candidate patch of every query patch.

#include <vector>

#include "quality/patch_basis.hpp"
#include "quality/patch_image.hpp"
#include "quality/patch_tree.hpp"

namespace texgen::synthesis::detail {

struct NearestPatches {
  std::vector<int> index;       ///< per query patch: the nearest candidate patch
  std::vector<float> distance;  ///< its squared distance, summed over the k*k*3 values
};

/// For each patch of `queries` (coordinates `query_coords` along `basis`, as the tree's) the
/// candidate patch of least patch_beats distance, ties to the lowest index: what brute force
/// over all candidates in index order with a strict `<` finds. Pruned with the tree's
/// coordinate lower bounds, widened by the basis' rounding allowances so that no candidate
/// that could tie or win is skipped. Parallel over query rows; the result does not depend on the
/// thread count. `hints` (empty, or a candidate or -1 per query) are candidates likely to
/// be near, tried first; they speed the search and do not change its result.
NearestPatches nearest_patches(const PatchImage& queries, const std::vector<float>& query_coords,
                               const PatchImage& candidates, const PatchTree& tree,
                               const PatchBasis& basis, const std::vector<int>& hints = {});

/// Hints for the reverse search: for each of `count` candidates of `field`'s queries, the
/// query that has it as its nearest at the least distance (-1 when none does). The distance
/// is symmetric, so the hint is within that distance.
std::vector<int> reverse_hints(const NearestPatches& field, int count);

}  // namespace texgen::synthesis::detail
