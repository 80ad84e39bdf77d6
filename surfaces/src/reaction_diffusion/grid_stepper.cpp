// The periodic grid's explicit kernel: rows with ghost cells (a copy of the opposite edge
// on each side, so every cell of a row is stepped by the same SIMD code), stepped in
// parallel row blocks by stencil_rows().

#include <algorithm>
#include <vector>

#include <hwy/aligned_allocator.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reaction_diffusion/grid_stencil.hpp"
#include "reaction_diffusion/stepper_impl.hpp"

namespace texgen::surfaces::rd::detail {
namespace {

/// Offset of cell 0 in its row: the left ghost sits just before it, and rows start
/// 64-byte aligned.
constexpr std::size_t kLead = 8;

/// One species on the grid: n rows of `stride` doubles, cell (i, j) at j·stride + kLead + i,
/// ghosts at kLead - 1 and kLead + n.
class Plane {
 public:
  Plane() = default;
  Plane(std::size_t n, std::size_t stride)
      : n_(n), stride_(stride), data_(hwy::AllocateAligned<double>(n * stride)) {
    std::fill(data_.get(), data_.get() + n * stride, 0.0);
  }
  double* row(std::size_t j) { return data_.get() + j * stride_ + kLead; }
  const double* row(std::size_t j) const { return data_.get() + j * stride_ + kLead; }
  void set_ghosts(std::size_t j) {
    double* r = row(j);
    r[-1] = r[n_ - 1];
    r[n_] = r[0];
  }

 private:
  std::size_t n_ = 0, stride_ = 0;
  hwy::AlignedFreeUniquePtr<double[]> data_;
};

class GridStepper final : public StepperImpl {
 public:
  GridStepper(const Reaction& r, const DiffusionOperator& op, const std::vector<double>& beta,
              const std::vector<std::uint8_t>& frozen)
      : n_(static_cast<std::size_t>(op.periodic_grid.cells)),
        stride_((kLead + n_ + 1 + 7) / 8 * 8),
        beta_(beta) {
    kernel = "grid-stencil";
    constants_.model = r.model;
    constants_.cell = CellConstants::of(r);
    constants_.inverse_mass = 1.0 / op.mass[0];  // every cell has mass h²
    for (auto& p : planes_) p = Plane(n_, stride_);
    frozen_rows_.assign(n_ + 1, 0);
    for (std::size_t c = 0; c < frozen.size(); ++c) {
      if (frozen[c] != 0) frozen_.push_back(c);
    }
    // frozen_ is sorted by cell, hence by row: frozen_rows_[j] is the first of row j.
    for (std::size_t j = 0, k = 0; j <= n_; ++j) {
      while (k < frozen_.size() && frozen_[k] / n_ < j) ++k;
      frozen_rows_[j] = k;
    }
  }

  void load(const Concentrations& state) override {
    check_state_size(state, n_ * n_);
    for (std::size_t j = 0; j < n_; ++j) {
      std::copy_n(state.a.data() + j * n_, n_, a(now_).row(j));
      std::copy_n(state.b.data() + j * n_, n_, b(now_).row(j));
      a(now_).set_ghosts(j);
      b(now_).set_ghosts(j);
    }
    stepped_ = false;
  }

  void store(Concentrations& state) const override {
    state.a.resize(n_ * n_);
    state.b.resize(n_ * n_);
    for (std::size_t j = 0; j < n_; ++j) {
      std::copy_n(a(now_).row(j), n_, state.a.data() + j * n_);
      std::copy_n(b(now_).row(j), n_, state.b.data() + j * n_);
    }
  }

  void advance(double dt, long steps) override {
    constants_.dt = dt;
    for (long s = 0; s < steps; ++s) {
      const int from = now_, to = 1 - now_;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_, 8), [&](const auto& range) {
        step_rows(from, to, range.begin(), range.end());
      });
      now_ = to;
    }
    stepped_ = true;
  }

  double last_change() const override {
    if (!stepped_) return 0.0;
    double worst = 0.0;
    for (std::size_t j = 0; j < n_; ++j) {
      worst = std::max({worst, max_difference(a(now_).row(j), a(1 - now_).row(j), n_),
                        max_difference(b(now_).row(j), b(1 - now_).row(j), n_)});
    }
    return worst;
  }

  bool healthy(double bound) const override {
    for (std::size_t j = 0; j < n_; ++j) {
      if (!all_below(a(now_).row(j), n_, bound) || !all_below(b(now_).row(j), n_, bound)) {
        return false;
      }
    }
    return true;
  }

 private:
  Plane& a(int k) { return planes_[2 * k]; }
  Plane& b(int k) { return planes_[2 * k + 1]; }
  const Plane& a(int k) const { return planes_[2 * k]; }
  const Plane& b(int k) const { return planes_[2 * k + 1]; }

  /// Rows [j0, j1) of state `to` from state `from`.
  void step_rows(int from, int to, std::size_t j0, std::size_t j1) {
    std::vector<StencilRow> rows(j1 - j0);
    for (std::size_t j = j0; j < j1; ++j) {
      const std::size_t south = (j + n_ - 1) % n_, north = (j + 1) % n_;
      StencilRow& row = rows[j - j0];
      row.a[0] = a(from).row(south), row.a[1] = a(from).row(j), row.a[2] = a(from).row(north);
      row.b[0] = b(from).row(south), row.b[1] = b(from).row(j), row.b[2] = b(from).row(north);
      row.beta = beta_.data() + j * n_;
      row.out_a = a(to).row(j);
      row.out_b = b(to).row(j);
      row.count = n_;
    }
    stencil_rows(constants_, rows.data(), rows.size());
    for (std::size_t j = j0; j < j1; ++j) {
      for (std::size_t k = frozen_rows_[j]; k < frozen_rows_[j + 1]; ++k) {
        const std::size_t i = frozen_[k] - j * n_;
        a(to).row(j)[i] = a(from).row(j)[i];
        b(to).row(j)[i] = b(from).row(j)[i];
      }
      a(to).set_ghosts(j);
      b(to).set_ghosts(j);
    }
  }

  std::size_t n_, stride_;
  StencilConstants constants_;
  std::vector<double> beta_;
  std::vector<std::size_t> frozen_;       ///< frozen cells, ascending
  std::vector<std::size_t> frozen_rows_;  ///< n + 1 offsets into frozen_, one per row
  Plane planes_[4];                       ///< a, b of state 0; a, b of state 1
  int now_ = 0;
  bool stepped_ = false;
};

}  // namespace

std::unique_ptr<StepperImpl> make_grid_stepper(const Reaction& reaction,
                                               const DiffusionOperator& op,
                                               const std::vector<double>& beta,
                                               const std::vector<std::uint8_t>& frozen) {
  return std::make_unique<GridStepper>(reaction, op, beta, frozen);
}

}  // namespace texgen::surfaces::rd::detail
