// The mesh's explicit kernel: M⁻¹L as sliced ELL (its off-diagonal entries in slices of
// kEllSlice rows padded to the slice's longest row, so the inner loop has a fixed trip
// count; the diagonal and the mass apart, folded in) in reverse Cuthill-McKee order (a row's
// neighbours sit close in memory), the two species interleaved per cell so one 16-byte load
// fetches a neighbour's (a, b); stepped by ell_slices(). It agrees with the CSR kernel to
// rounding (M⁻¹ is applied to each entry instead of to the row's sum).

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reaction_diffusion/mesh_ell_kernel.hpp"
#include "reaction_diffusion/stepper_impl.hpp"
#include "reaction_diffusion/vertex_order.hpp"

namespace texgen::surfaces::rd::detail {
namespace {

/// M⁻¹L in sliced ELL form, rows and columns in the new order.
struct SlicedEll {
  std::vector<std::size_t> slice_start;  ///< first entry of each slice (+ the end)
  std::vector<int> width;                ///< entries per row in each slice
  std::vector<int> column;               ///< 2 × new cell index; padding = the row's own
  std::vector<double> weight;            ///< L_ij / M_i; padding = 0
  std::vector<double> diagonal;          ///< L_ii / M_i per row; padding rows 0
  EllMatrix view() const {
    return {slice_start.data(), width.data(), column.data(), weight.data(), diagonal.data()};
  }
};

/// Row i's off-diagonal entries of m.
int off_diagonal_count(const Eigen::SparseMatrix<double, Eigen::RowMajor>& m, int i) {
  int count = 0;
  for (int e = m.outerIndexPtr()[i]; e < m.outerIndexPtr()[i + 1]; ++e) {
    count += m.innerIndexPtr()[e] != i ? 1 : 0;
  }
  return count;
}

SlicedEll build_ell(const Eigen::SparseMatrix<double, Eigen::RowMajor>& m,
                    const Eigen::VectorXd& mass, const std::vector<int>& order,
                    const std::vector<int>& rank) {
  const std::size_t n = order.size();
  const std::size_t slices = (n + kEllSlice - 1) / kEllSlice;
  SlicedEll ell;
  ell.slice_start.assign(slices + 1, 0);
  ell.width.assign(slices, 0);
  for (std::size_t s = 0; s < slices; ++s) {
    int w = 0;
    for (std::size_t r = s * kEllSlice; r < std::min(n, (s + 1) * kEllSlice); ++r) {
      w = std::max(w, off_diagonal_count(m, order[r]));
    }
    ell.width[s] = w;
    ell.slice_start[s + 1] = ell.slice_start[s] + kEllSlice * static_cast<std::size_t>(w);
  }
  ell.column.assign(ell.slice_start.back(), 0);
  ell.weight.assign(ell.slice_start.back(), 0.0);
  ell.diagonal.assign(slices * kEllSlice, 0.0);
  for (std::size_t s = 0; s < slices; ++s) {
    const auto w = static_cast<std::size_t>(ell.width[s]);
    for (std::size_t r = 0; r < kEllSlice; ++r) {
      const std::size_t row = s * kEllSlice + r;
      const std::size_t base = ell.slice_start[s] + r * w;
      std::size_t k = 0;
      if (row < n) {
        const int i = order[row];
        for (int e = m.outerIndexPtr()[i]; e < m.outerIndexPtr()[i + 1]; ++e) {
          const int j = m.innerIndexPtr()[e];
          const double entry = m.valuePtr()[e] / mass[i];
          if (j == i) {
            ell.diagonal[row] += entry;
            continue;
          }
          ell.column[base + k] = 2 * rank[static_cast<std::size_t>(j)];
          ell.weight[base + k] = entry;
          ++k;
        }
      }
      // Padding (and the rows past n in the last slice) reads the row's own cell, times 0.
      for (; k < w; ++k) ell.column[base + k] = 2 * static_cast<int>(std::min(row, n - 1));
    }
  }
  return ell;
}

class MeshStepper final : public StepperImpl {
 public:
  MeshStepper(const Reaction& r, const DiffusionOperator& op, const std::vector<double>& beta,
              const std::vector<std::uint8_t>& frozen)
      : n_(beta.size()), padded_((n_ + kEllSlice - 1) / kEllSlice * kEllSlice) {
    kernel = "mesh-ell";
    step_.model = r.model;
    step_.cell = CellConstants::of(r);
    Eigen::SparseMatrix<double, Eigen::RowMajor> stiffness = op.stiffness;
    stiffness.makeCompressed();
    order_ = reverse_cuthill_mckee(stiffness);
    std::vector<int> rank(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      rank[static_cast<std::size_t>(order_[k])] = static_cast<int>(k);
    }
    ell_ = build_ell(stiffness, op.mass, order_, rank);
    beta_.assign(padded_, 0.0);
    for (std::size_t k = 0; k < n_; ++k) {
      const auto cell = static_cast<std::size_t>(order_[k]);
      beta_[k] = beta[cell];
      if (!frozen.empty() && frozen[cell] != 0) frozen_.push_back(k);
    }
    for (auto& state : state_) state.assign(2 * padded_, 0.0);
  }

  void load(const Concentrations& state) override {
    check_state_size(state, n_);
    for (std::size_t k = 0; k < n_; ++k) {
      const auto cell = static_cast<std::size_t>(order_[k]);
      state_[now_][2 * k] = state.a[cell];
      state_[now_][2 * k + 1] = state.b[cell];
    }
    stepped_ = false;
  }

  void store(Concentrations& state) const override {
    state.a.resize(n_);
    state.b.resize(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      const auto cell = static_cast<std::size_t>(order_[k]);
      state.a[cell] = state_[now_][2 * k];
      state.b[cell] = state_[now_][2 * k + 1];
    }
  }

  void advance(double dt, long steps) override {
    EllStep step = step_;
    step.dt = dt;
    step.beta = beta_.data();
    const EllMatrix matrix = ell_.view();
    for (long s = 0; s < steps; ++s) {
      const int from = now_, to = 1 - now_;
      step.from = state_[from].data();
      step.to = state_[to].data();
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, ell_.width.size(), 64),
          [&](const auto& range) { ell_slices(matrix, step, range.begin(), range.end()); });
      double* out = state_[to].data();
      for (const std::size_t k : frozen_) {
        out[2 * k] = state_[from][2 * k], out[2 * k + 1] = state_[from][2 * k + 1];
      }
      // The padding rows past n stay 0 (nothing runs away or divides by 0 there).
      std::fill(out + 2 * n_, out + 2 * padded_, 0.0);
      now_ = to;
    }
    stepped_ = true;
  }

  double last_change() const override {
    if (!stepped_) return 0.0;
    return max_difference(state_[now_].data(), state_[1 - now_].data(), 2 * n_);
  }

  bool healthy(double bound) const override {
    return all_below(state_[now_].data(), 2 * n_, bound);
  }

 private:
  std::size_t n_, padded_;
  EllStep step_;
  std::vector<int> order_;  ///< order_[k] = the caller's cell at position k
  SlicedEll ell_;
  std::vector<double> beta_;         ///< per position (padded to whole slices)
  std::vector<std::size_t> frozen_;  ///< frozen positions
  std::vector<double> state_[2];     ///< (a, b) per position (padded)
  int now_ = 0;
  bool stepped_ = false;
};

}  // namespace

std::unique_ptr<StepperImpl> make_mesh_stepper(const Reaction& reaction,
                                               const DiffusionOperator& op,
                                               const std::vector<double>& beta,
                                               const std::vector<std::uint8_t>& frozen) {
  return std::make_unique<MeshStepper>(reaction, op, beta, frozen);
}

}  // namespace texgen::surfaces::rd::detail
