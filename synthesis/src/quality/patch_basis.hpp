#pragma once
/// \file
/// Internal: a few orthonormal directions of patch space, strongest first (principal
/// components of a sample of patches), and every patch's coordinates along them. The squared
/// distance between two patches' coordinates is a lower bound of the patches' squared
/// distance (a projection onto an orthonormal subspace shortens every vector), up to the
/// rounding allowance `rounding`; the search prunes with it.

#include <vector>

#include "quality/patch_image.hpp"

namespace texgen::synthesis::detail {

struct PatchBasis {
  int values = 0;  ///< k*k*3, the length of a patch vector (row, pixel, channel order)
  int dims = 0;    ///< coordinates per patch, a multiple of 8 (zero directions pad)
  std::vector<float> directions;  ///< values x dims, one direction after the other
  /// Bound on the length of the rounding error of a difference of two computed coordinate
  /// vectors (float products of patches no longer than the images allow).
  float rounding = 0.0f;
  /// Bound (with a factor 2 to spare) on the relative rounding error of a float sum of
  /// squared differences over a patch (values terms) or over coordinates (dims terms).
  double relative = 0.0;
};

/// The leading principal components (at most `wanted` of them) of a strided sample of the
/// patches of `a` and `b` (same k).
PatchBasis patch_basis(const PatchImage& a, const PatchImage& b, int wanted);

/// Coordinates of every patch of `image` along `basis`: count() x dims, patch after patch.
std::vector<float> project_patches(const PatchImage& image, const PatchBasis& basis);

}  // namespace texgen::synthesis::detail
