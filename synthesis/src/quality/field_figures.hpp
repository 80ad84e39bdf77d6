#pragma once
/// \file
/// Internal: the figures read from the output's nearest-neighbour field (output patch ->
/// exemplar patch): verbatim-copy regions and exemplar usage.

#include <vector>

namespace texgen::synthesis::detail {

struct CopyFigures {
  double fraction = 0;     ///< positions in regions of at least min_area
  double largest = 0;      ///< the largest region / positions
  double mean_region = 0;  ///< mean over positions of their region's area
};

/// Regions: 4-connected output patch positions (columns x rows grid) whose nearest exemplar
/// patch (`nearest`, row-major in an exemplar grid `exemplar_columns` wide) lies at the same
/// offset.
CopyFigures copy_figures(const std::vector<int>& nearest, int columns, int rows,
                         int exemplar_columns, int min_area);

struct UsageFigures {
  double entropy = 0;  ///< normalised usage entropy in [0,1]
  double unused = 0;   ///< fraction of exemplar patches never used
};

/// How `nearest` uses the `exemplar_patches` exemplar patches.
UsageFigures usage_figures(const std::vector<int>& nearest, int exemplar_patches);

}  // namespace texgen::synthesis::detail
