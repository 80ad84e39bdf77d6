#include <cmath>

#include "quality/field_figures.hpp"

namespace texgen::synthesis::detail {

UsageFigures usage_figures(const std::vector<int>& nearest, int exemplar_patches) {
  std::vector<double> uses(static_cast<size_t>(exemplar_patches), 0.0);
  for (const int n : nearest) uses[static_cast<size_t>(n)] += 1;
  const double count = static_cast<double>(nearest.size());
  double entropy = 0;
  long long unused = 0;
  for (const double u : uses) {
    if (u == 0) {
      ++unused;
      continue;
    }
    const double p = u / count;
    entropy -= p * std::log(p);
  }
  UsageFigures figures;
  // One exemplar patch: its use is the only one possible, i.e. uniform.
  figures.entropy =
      exemplar_patches > 1 ? entropy / std::log(static_cast<double>(exemplar_patches)) : 1.0;
  figures.unused = static_cast<double>(unused) / exemplar_patches;
  return figures;
}

}  // namespace texgen::synthesis::detail
