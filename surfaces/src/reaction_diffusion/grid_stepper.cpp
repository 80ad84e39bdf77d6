// The periodic grid's explicit kernel. Rows carry kGhosts ghost columns on each side (copies
// of the opposite edge), so every cell of a row is stepped by the same SIMD code. Steps go
// kSweep at a time (temporal blocking) over tiles of kTileRows × kTileColumns cells in
// parallel: a tile's sweep keeps its intermediate rows in a small ring (in the core's first
// cache level) and recomputes a margin of kSweep - 1 cells on each side that its neighbours
// compute too. Each cell of each step is computed from the same inputs by the same code
// whatever the tiling, the sweep length or the thread count: the same bits.

#include <algorithm>
#include <vector>

#include <hwy/aligned_allocator.h>
#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "reaction_diffusion/grid_stencil.hpp"
#include "reaction_diffusion/stepper_impl.hpp"

namespace texgen::surfaces::rd::detail {
namespace {

/// Steps per sweep (≤ kGhosts), and the tile: the margins recomputed cost about
/// (kSweep - 1) · (1 / kTileRows + 1 / kTileColumns) of the work.
constexpr long kSweep = 4;
constexpr long kTileRows = 64;
constexpr long kTileColumns = 128;  ///< a multiple of 8: tiles start 64-byte aligned

/// An n × n plane with ghost columns (see PlaneView), owning its memory.
class Plane {
 public:
  Plane() = default;
  Plane(std::size_t n, std::size_t stride)
      : n_(n), data_(hwy::AllocateAligned<double>(n * stride)) {
    std::fill(data_.get(), data_.get() + n * stride, 0.0);
    view_ = {data_.get(), stride};
  }
  const PlaneView& view() const { return view_; }
  double* row(std::size_t j) const { return view_.row(j); }
  /// Copies the opposite edges into row j's ghost columns (n ≥ kGhosts).
  void set_ghosts(std::size_t j) const {
    double* r = row(j);
    for (std::size_t g = 1; g <= kGhosts; ++g) {
      r[-static_cast<std::ptrdiff_t>(g)] = r[n_ - g];
      r[n_ + g - 1] = r[g - 1];
    }
  }

 private:
  std::size_t n_ = 0;
  hwy::AlignedFreeUniquePtr<double[]> data_;
  PlaneView view_;
};

class GridStepper final : public StepperImpl {
 public:
  GridStepper(const Reaction& r, const DiffusionOperator& op, const std::vector<double>& beta,
              const std::vector<std::uint8_t>& frozen)
      : n_(static_cast<std::size_t>(op.periodic_grid.cells)),
        stride_((kLead + n_ + kGhosts + 7) / 8 * 8),
        sweeps_(n_ >= 2 * kGhosts) {
    kernel = "grid-stencil";
    constants_.model = r.model;
    constants_.cell = CellConstants::of(r);
    constants_.inverse_mass = 1.0 / op.mass[0];  // every cell has mass h²
    for (auto& p : planes_) p = Plane(n_, stride_);
    beta_ = Plane(n_, stride_);
    for (std::size_t j = 0; j < n_; ++j) {
      std::copy_n(beta.data() + j * n_, n_, beta_.row(j));
      if (sweeps_) beta_.set_ghosts(j);
    }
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
      set_ghosts(now_, j);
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
    // Sweeps (not with frozen cells), then one plain step: last_change() compares the
    // last two steps.
    while (sweeps_ && frozen_.empty() && steps > 2) {
      const long sweep = std::min(kSweep, steps - 1);
      sweep_all(now_, 1 - now_, sweep);
      now_ = 1 - now_;
      steps -= sweep;
    }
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
  const Plane& a(int k) const { return planes_[2 * k]; }
  const Plane& b(int k) const { return planes_[2 * k + 1]; }

  void set_ghosts(int state, std::size_t j) const {
    if (sweeps_) {
      a(state).set_ghosts(j);
      b(state).set_ghosts(j);
      return;
    }
    for (const Plane* p : {&a(state), &b(state)}) {  // n < 2 kGhosts: plain steps need one
      double* r = p->row(j);
      r[-1] = r[n_ - 1];
      r[n_] = r[0];
    }
  }

  /// `sweep` steps of every tile from state `from` into state `to`, then its ghosts.
  void sweep_all(int from, int to, long sweep) {
    const long n = static_cast<long>(n_);
    const long rows = (n + kTileRows - 1) / kTileRows,
               columns = (n + kTileColumns - 1) / kTileColumns;
    tbb::parallel_for(
        tbb::blocked_range2d<long>(0, rows, 1, 0, columns, 1), [&](const auto& range) {
          Ring& ring = rings_.local();
          if (!ring.data) {
            const std::size_t size = ring_doubles(kTileColumns, kSweep);
            ring.data = hwy::AllocateAligned<double>(size);
            std::fill(ring.data.get(), ring.data.get() + size, 0.0);
          }
          for (long tr = range.rows().begin(); tr < range.rows().end(); ++tr) {
            for (long tc = range.cols().begin(); tc < range.cols().end(); ++tc) {
              SweepTile tile;
              tile.from_a = a(from).view(), tile.from_b = b(from).view();
              tile.to_a = a(to).view(), tile.to_b = b(to).view();
              tile.beta = beta_.view();
              tile.n = n_;
              tile.steps = sweep;
              tile.r0 = tr * kTileRows, tile.r1 = std::min(n, (tr + 1) * kTileRows);
              tile.c0 = tc * kTileColumns, tile.c1 = std::min(n, (tc + 1) * kTileColumns);
              tile.ring = ring.data.get();
              stencil_sweep(constants_, tile);
            }
          }
        });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_, 64), [&](const auto& range) {
      for (std::size_t j = range.begin(); j < range.end(); ++j) set_ghosts(to, j);
    });
  }

  /// Rows [j0, j1) of state `to` from state `from`, one plain step.
  void step_rows(int from, int to, std::size_t j0, std::size_t j1) const {
    std::vector<StencilRow> rows(j1 - j0);
    for (std::size_t j = j0; j < j1; ++j) {
      const std::size_t south = (j + n_ - 1) % n_, north = (j + 1) % n_;
      StencilRow& row = rows[j - j0];
      row.a[0] = a(from).row(south), row.a[1] = a(from).row(j), row.a[2] = a(from).row(north);
      row.b[0] = b(from).row(south), row.b[1] = b(from).row(j), row.b[2] = b(from).row(north);
      row.beta = beta_.row(j);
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
      set_ghosts(to, j);
    }
  }

  std::size_t n_, stride_;
  bool sweeps_;  ///< n ≥ 2 kGhosts: ghost columns of full width, tiles swept
  StencilConstants constants_;
  Plane beta_;
  std::vector<std::size_t> frozen_;       ///< frozen cells, ascending
  std::vector<std::size_t> frozen_rows_;  ///< n + 1 offsets into frozen_, one per row
  Plane planes_[4];                       ///< a, b of state 0; a, b of state 1
  struct Ring {
    hwy::AlignedFreeUniquePtr<double[]> data;
  };
  tbb::enumerable_thread_specific<Ring> rings_;  ///< one sweep's intermediate rows per thread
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
