#include "quality/patch_basis.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Dense>

namespace texgen::synthesis::detail {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The k*k*3 values of patch `index`, row by row, pixel by pixel, R G B.
void patch_vector(const PatchImage& image, int index, float* out) {
  const Float4* p = image.patch(index);
  for (int r = 0; r < image.k; ++r) {
    const Float4* row = p + static_cast<size_t>(r) * static_cast<size_t>(image.width);
    for (int x = 0; x < image.k; ++x) {
      *out++ = row[x][0];
      *out++ = row[x][1];
      *out++ = row[x][2];
    }
  }
}

/// Patches sampled from one image for the covariance: about `target`, evenly strided.
std::vector<int> sample(const PatchImage& image, int target) {
  const int step = std::max(1, (image.count() + target - 1) / target);
  std::vector<int> picked;
  for (int i = 0; i < image.count(); i += step) picked.push_back(i);
  return picked;
}

}  // namespace

PatchBasis patch_basis(const PatchImage& a, const PatchImage& b, int wanted) {
  constexpr int kSamplesPerImage = 1024;
  const int values = a.k * a.k * 3;
  const std::vector<int> from_a = sample(a, kSamplesPerImage), from_b = sample(b, kSamplesPerImage);
  const int n = static_cast<int>(from_a.size() + from_b.size());
  RowMatrix x(n, values);
  for (size_t i = 0; i < from_a.size(); ++i) {
    patch_vector(a, from_a[i], x.row(static_cast<Eigen::Index>(i)).data());
  }
  for (size_t i = 0; i < from_b.size(); ++i) {
    patch_vector(b, from_b[i], x.row(static_cast<Eigen::Index>(from_a.size() + i)).data());
  }
  const Eigen::RowVectorXf mean = x.colwise().mean();
  x.rowwise() -= mean;
  const Eigen::MatrixXd covariance = (x.transpose() * x).cast<double>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);

  PatchBasis basis;
  basis.values = values;
  const int used = std::min(wanted, values);
  basis.dims = (used + 7) / 8 * 8;
  basis.directions.assign(static_cast<size_t>(values) * static_cast<size_t>(basis.dims), 0.0f);
  const Eigen::MatrixXd& vectors = solver.eigenvectors();  // ascending eigenvalues
  for (int d = 0; d < used; ++d) {
    const Eigen::Index column = values - 1 - d;
    for (int v = 0; v < values; ++v) {
      basis.directions[static_cast<size_t>(d) * static_cast<size_t>(values) +
                       static_cast<size_t>(v)] = static_cast<float>(vectors(v, column));
    }
  }

  // A float dot product of n terms errs by at most gamma_n * sum |x_i w_i| <= gamma_n |x| |w|
  // (any summation order); |w| = 1 and |x| <= k sqrt(3) max|value|. A difference of two
  // coordinate vectors then errs by at most twice sqrt(dims) times that.
  const double unit = std::ldexp(1.0, -24);
  const double gamma = values * unit / (1.0 - values * unit);
  const double longest = a.k * std::sqrt(3.0) * std::max<double>(a.max_abs, b.max_abs);
  basis.rounding = static_cast<float>(2.0 * std::sqrt(static_cast<double>(basis.dims)) * gamma *
                                      longest * 1.001);
  // A float sum of n rounded squares of rounded differences errs by a relative gamma_{n+2}
  // at most; twice that, for a patch (values terms) or coordinates (dims terms).
  basis.relative = 2.0 * (values + basis.dims + 4) * unit;
  return basis;
}

std::vector<float> project_patches(const PatchImage& image, const PatchBasis& basis) {
  constexpr int kBlock = 256;
  const int count = image.count();
  std::vector<float> coords(static_cast<size_t>(count) * static_cast<size_t>(basis.dims));
  const Eigen::Map<const Eigen::MatrixXf> directions(basis.directions.data(), basis.values,
                                                     basis.dims);
  const int blocks = (count + kBlock - 1) / kBlock;
  tbb::parallel_for(tbb::blocked_range<int>(0, blocks), [&](const tbb::blocked_range<int>& range) {
    RowMatrix x(kBlock, basis.values);
    RowMatrix y(kBlock, basis.dims);
    for (int block = range.begin(); block != range.end(); ++block) {
      const int first = block * kBlock;
      const int rows = std::min(kBlock, count - first);
      for (int i = 0; i < rows; ++i) patch_vector(image, first + i, x.row(i).data());
      y.topRows(rows).noalias() = x.topRows(rows) * directions;
      std::memcpy(&coords[static_cast<size_t>(first) * static_cast<size_t>(basis.dims)], y.data(),
                  sizeof(float) * static_cast<size_t>(rows) * static_cast<size_t>(basis.dims));
    }
  });
  return coords;
}

}  // namespace texgen::synthesis::detail
