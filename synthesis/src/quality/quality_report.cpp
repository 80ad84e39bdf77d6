#include "texgen/synthesis/quality/quality_report.hpp"

#include "quality/field_figures.hpp"
#include "quality/image_figures.hpp"
#include "quality/nearest_patches.hpp"
#include "quality/patch_basis.hpp"
#include "quality/patch_image.hpp"
#include "quality/patch_tree.hpp"
#include "texgen/core/error.hpp"

namespace texgen::synthesis {
namespace {

/// Basis coordinates per patch. On natural textures (7x7 patches) 32 leave 1 or 2
/// candidates in 1000 to compare in full; 24 and 48 searched no faster.
constexpr int kBasisDims = 32;
static_assert(kBasisDims >= detail::PatchTree::kLeadDims);

/// Mean per-value squared distance: the sum of the squared patch distances over
/// #patches * k*k*3.
double mean_distance(const std::vector<float>& distances, int k) {
  double sum = 0;
  for (const float d : distances) sum += static_cast<double>(d);
  return sum / (static_cast<double>(distances.size()) * k * k * 3);
}

}  // namespace

QualityReport measure_quality(const OIIO::ImageBuf& exemplar, const OIIO::ImageBuf& output,
                              const QualityOptions& options) {
  const int k = options.patch;
  if (k < 3 || k % 2 == 0) {
    throw core::Error("quality patch size " + std::to_string(k),
                      "give an odd side of at least 3 pixels (default 7)");
  }
  const detail::PatchImage ex = detail::make_patch_image(exemplar, k, "exemplar");
  const detail::PatchImage out = detail::make_patch_image(output, k, "output");

  const detail::PatchBasis basis = detail::patch_basis(ex, out, kBasisDims);
  const std::vector<float> ex_coords = detail::project_patches(ex, basis);
  const std::vector<float> out_coords = detail::project_patches(out, basis);

  // Output -> exemplar first: its field gives the reverse search a near candidate for every
  // exemplar patch some output patch copies.
  const detail::NearestPatches to_exemplar = detail::nearest_patches(
      out, out_coords, ex, detail::build_patch_tree(ex, ex_coords, basis.dims), basis);
  const detail::NearestPatches to_output = detail::nearest_patches(
      ex, ex_coords, out, detail::build_patch_tree(out, out_coords, basis.dims), basis,
      detail::reverse_hints(to_exemplar, ex.count()));

  QualityReport report;
  report.patch = k;
  report.coherence = mean_distance(to_exemplar.distance, k);
  report.completeness = mean_distance(to_output.distance, k);
  const detail::CopyFigures copies = detail::copy_figures(to_exemplar.index, out.columns, out.rows,
                                                          ex.columns, kCopyRegionMinArea);
  report.copy_fraction = copies.fraction;
  report.max_copy = copies.largest;
  report.mean_copy_region = copies.mean_region;
  const detail::UsageFigures usage = detail::usage_figures(to_exemplar.index, ex.count());
  report.usage_entropy = usage.entropy;
  report.unused = usage.unused;
  report.hist_w1 = detail::histogram_w1(ex, out);
  report.spectrum_distance = detail::spectrum_distance(ex, out);
  return report;
}

}  // namespace texgen::synthesis
