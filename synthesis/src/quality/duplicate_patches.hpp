#pragma once
/// \file
/// Internal: exact duplicates among an image's patches. A duplicate is as near to any query
/// as the patch it repeats, and ties go to the lowest index, so the search needs only the
/// lowest of each group; images with flat areas would otherwise have thousands of tied
/// candidates.

#include <vector>

#include "quality/patch_image.hpp"

namespace texgen::synthesis::detail {

/// For every patch of `image`, the lowest index of a patch with the same values (its own
/// index when it is unique).
std::vector<int> lowest_duplicates(const PatchImage& image);

}  // namespace texgen::synthesis::detail
