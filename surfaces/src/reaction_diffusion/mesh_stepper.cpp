// The mesh's explicit kernel: the stiffness as sliced ELL (slices of kSlice rows padded to
// the slice's longest row, so the inner loop has a fixed trip count) in reverse
// Cuthill-McKee order, the two species interleaved per cell so one 16-byte load fetches a
// neighbour's (a, b). Each row sums its entries in the stiffness' own order, so the numbers
// are the CSR kernel's.

#include <algorithm>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "reaction_diffusion/cell_update.hpp"
#include "reaction_diffusion/stepper_impl.hpp"
#include "reaction_diffusion/vertex_order.hpp"

namespace texgen::surfaces::rd::detail {
namespace {

/// (a, b) of one cell: GCC/Clang vector extension, two doubles, one SSE2 register.
typedef double Pair __attribute__((vector_size(16)));

constexpr std::size_t kSlice = 8;  ///< rows per ELL slice

/// The stiffness in sliced ELL form, rows and columns in the new order.
struct SlicedEll {
  std::vector<std::size_t> slice_start;  ///< first entry of each slice (+ the end)
  std::vector<int> width;                ///< entries per row in each slice
  std::vector<int> column;               ///< new cell index; padding = the row itself
  std::vector<double> value;             ///< padding = 0
};

SlicedEll build_ell(const Eigen::SparseMatrix<double, Eigen::RowMajor>& m,
                    const std::vector<int>& order, const std::vector<int>& rank) {
  const std::size_t n = order.size();
  const std::size_t slices = (n + kSlice - 1) / kSlice;
  SlicedEll ell;
  ell.slice_start.assign(slices + 1, 0);
  ell.width.assign(slices, 0);
  for (std::size_t s = 0; s < slices; ++s) {
    int w = 0;
    for (std::size_t r = s * kSlice; r < std::min(n, (s + 1) * kSlice); ++r) {
      w = std::max(w,
                   static_cast<int>(m.outerIndexPtr()[order[r] + 1] - m.outerIndexPtr()[order[r]]));
    }
    ell.width[s] = w;
    ell.slice_start[s + 1] = ell.slice_start[s] + kSlice * static_cast<std::size_t>(w);
  }
  ell.column.assign(ell.slice_start.back(), 0);
  ell.value.assign(ell.slice_start.back(), 0.0);
  for (std::size_t s = 0; s < slices; ++s) {
    const auto w = static_cast<std::size_t>(ell.width[s]);
    for (std::size_t r = 0; r < kSlice; ++r) {
      const std::size_t row = s * kSlice + r;
      const std::size_t base = ell.slice_start[s] + r * w;
      std::size_t k = 0;
      if (row < n) {
        for (int e = m.outerIndexPtr()[order[row]]; e < m.outerIndexPtr()[order[row] + 1];
             ++e, ++k) {
          ell.column[base + k] = rank[static_cast<std::size_t>(m.innerIndexPtr()[e])];
          ell.value[base + k] = m.valuePtr()[e];
        }
      }
      // Padding (and the rows past n in the last slice) reads the row's own cell, times 0.
      for (; k < w; ++k) ell.column[base + k] = static_cast<int>(std::min(row, n - 1));
    }
  }
  return ell;
}

/// Σ_k value[k]·u[column[k]] for (a, b) at once, k in the stored order; W fixed (unrolled)
/// or, for W = 0, `width`.
template <int W>
inline Pair row_sum(const int* column, const double* value, const Pair* u, int width) {
  Pair sum = {0.0, 0.0};
  if constexpr (W > 0) {
#pragma GCC unroll 16
    for (int k = 0; k < W; ++k) sum = sum + value[k] * u[column[k]];
  } else {
    for (int k = 0; k < width; ++k) sum = sum + value[k] * u[column[k]];
  }
  return sum;
}

class MeshStepper final : public StepperImpl {
 public:
  MeshStepper(const Reaction& r, const DiffusionOperator& op, const std::vector<double>& beta,
              const std::vector<std::uint8_t>& frozen)
      : model_(r.model), constants_(CellConstants::of(r)), n_(beta.size()) {
    kernel = "mesh-ell";
    Eigen::SparseMatrix<double, Eigen::RowMajor> stiffness = op.stiffness;
    stiffness.makeCompressed();
    order_ = reverse_cuthill_mckee(stiffness);
    std::vector<int> rank(n_);
    for (std::size_t k = 0; k < n_; ++k)
      rank[static_cast<std::size_t>(order_[k])] = static_cast<int>(k);
    ell_ = build_ell(stiffness, order_, rank);
    inverse_mass_.resize(n_);
    beta_.resize(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      const auto cell = static_cast<std::size_t>(order_[k]);
      inverse_mass_[k] = 1.0 / op.mass[static_cast<Eigen::Index>(cell)];
      beta_[k] = beta[cell];
      if (!frozen.empty() && frozen[cell] != 0) frozen_.push_back(k);
    }
    std::sort(frozen_.begin(), frozen_.end());
    const std::size_t padded = ell_.width.size() * kSlice;
    for (auto& state : state_) state.assign(padded, Pair{0.0, 0.0});
    inverse_mass_.resize(padded, 0.0);
    beta_.resize(padded, 0.0);
  }

  void load(const Concentrations& state) override {
    check_state_size(state, n_);
    for (std::size_t k = 0; k < n_; ++k) {
      const auto cell = static_cast<std::size_t>(order_[k]);
      state_[now_][k] = Pair{state.a[cell], state.b[cell]};
    }
    stepped_ = false;
  }

  void store(Concentrations& state) const override {
    state.a.resize(n_);
    state.b.resize(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      const auto cell = static_cast<std::size_t>(order_[k]);
      state.a[cell] = state_[now_][k][0];
      state.b[cell] = state_[now_][k][1];
    }
  }

  void advance(double dt, long steps) override {
    with_model(model_, [&]<ReactionModel M>() {
      for (long s = 0; s < steps; ++s) {
        const int from = now_, to = 1 - now_;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ell_.width.size(), 64),
                          [&](const auto& range) {
                            for (std::size_t slice = range.begin(); slice < range.end(); ++slice) {
                              step_slice<M>(slice, dt, state_[from].data(), state_[to].data());
                            }
                          });
        for (const std::size_t k : frozen_) state_[to][k] = state_[from][k];
        now_ = to;
      }
    });
    stepped_ = true;
  }

  double last_change() const override {
    if (!stepped_) return 0.0;
    const Pair* x = state_[now_].data();
    const Pair* y = state_[1 - now_].data();
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n_, 8192), 0.0,
        [&](const tbb::blocked_range<std::size_t>& range, double worst) {
          for (std::size_t k = range.begin(); k < range.end(); ++k) {
            for (int s = 0; s < 2; ++s) {
              const double d = std::abs(x[k][s] - y[k][s]);
              worst = d > worst ? d : (std::isnan(d) ? HUGE_VAL : worst);
            }
          }
          return worst;
        },
        [](double p, double q) { return std::max(p, q); });
  }

  bool healthy(double bound) const override {
    const Pair* x = state_[now_].data();
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n_, 8192), true,
        [&](const tbb::blocked_range<std::size_t>& range, bool ok) {
          for (std::size_t k = range.begin(); k < range.end() && ok; ++k) {
            ok = std::abs(x[k][0]) < bound && std::abs(x[k][1]) < bound;
          }
          return ok;
        },
        [](bool p, bool q) { return p && q; });
  }

 private:
  template <ReactionModel M>
  void step_slice(std::size_t slice, double dt, const Pair* from, Pair* to) const {
    switch (ell_.width[slice]) {
      case 4:
        return slice_rows<M, 4>(slice, dt, from, to);
      case 5:
        return slice_rows<M, 5>(slice, dt, from, to);
      case 6:
        return slice_rows<M, 6>(slice, dt, from, to);
      case 7:
        return slice_rows<M, 7>(slice, dt, from, to);
      case 8:
        return slice_rows<M, 8>(slice, dt, from, to);
      case 9:
        return slice_rows<M, 9>(slice, dt, from, to);
      case 10:
        return slice_rows<M, 10>(slice, dt, from, to);
      default:
        return slice_rows<M, 0>(slice, dt, from, to);
    }
  }

  template <ReactionModel M, int W>
  void slice_rows(std::size_t slice, double dt, const Pair* from, Pair* to) const {
    const int width = ell_.width[slice];
    const int* column = ell_.column.data() + ell_.slice_start[slice];
    const double* value = ell_.value.data() + ell_.slice_start[slice];
    const std::size_t end = std::min(n_, (slice + 1) * kSlice);
    for (std::size_t k = slice * kSlice; k < end; ++k, column += width, value += width) {
      const Pair l = row_sum<W>(column, value, from, width);
      double next_a, next_b;
      update_cell<M>(constants_, beta_[k], from[k][0], from[k][1], l[0], l[1], inverse_mass_[k], dt,
                     next_a, next_b);
      to[k] = Pair{next_a, next_b};
    }
  }

  ReactionModel model_;
  CellConstants constants_;
  std::size_t n_;
  std::vector<int> order_;  ///< order_[k] = the caller's cell at position k
  SlicedEll ell_;
  std::vector<double> inverse_mass_, beta_;  ///< per position (padded to whole slices)
  std::vector<std::size_t> frozen_;          ///< frozen positions
  std::vector<Pair> state_[2];               ///< per position (padded)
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
