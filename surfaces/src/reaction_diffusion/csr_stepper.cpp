// The generic explicit kernel: the sparse product of the stiffness as given, fused with the
// reaction, one row per cell; optionally with each cell's own reaction constants (parameters
// varying over the domain).

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reaction_diffusion/cell_update.hpp"
#include "reaction_diffusion/stepper_impl.hpp"

namespace texgen::surfaces::rd::detail {
namespace {

class CsrStepper final : public StepperImpl {
 public:
  CsrStepper(const Reaction& r, const DiffusionOperator& op, const std::vector<double>& beta,
             const std::vector<std::uint8_t>& frozen, const std::vector<Reaction>& cells)
      : model_(r.model),
        constants_(CellConstants::of(r)),
        stiffness_(op.stiffness),
        inverse_mass_(op.mass.size()),
        beta_(beta),
        frozen_(frozen) {
    kernel = cells.empty() ? "csr" : "csr-varying";
    cell_constants_.reserve(cells.size());
    for (const Reaction& cell : cells) cell_constants_.push_back(CellConstants::of(cell));
    for (Eigen::Index i = 0; i < op.mass.size(); ++i) inverse_mass_[i] = 1.0 / op.mass[i];
    stiffness_.makeCompressed();
  }

  void load(const Concentrations& state) override {
    check_state_size(state, beta_.size());
    now_ = state;
    before_ = state;
    stepped_ = false;
  }
  void store(Concentrations& state) const override { state = now_; }

  void advance(double dt, long steps) override {
    with_model(model_, [&]<ReactionModel M>() {
      for (long s = 0; s < steps; ++s) {
        std::swap(now_, before_);
        step<M>(dt);
      }
    });
    stepped_ = true;
  }

  double last_change() const override {
    if (!stepped_) return 0.0;
    const std::size_t n = beta_.size();
    return std::max(max_difference(now_.a.data(), before_.a.data(), n),
                    max_difference(now_.b.data(), before_.b.data(), n));
  }
  bool healthy(double bound) const override {
    const std::size_t n = beta_.size();
    return all_below(now_.a.data(), n, bound) && all_below(now_.b.data(), n, bound);
  }

 private:
  /// now_ ← one step from before_.
  template <ReactionModel M>
  void step(double dt) {
    const int* outer = stiffness_.outerIndexPtr();
    const int* inner = stiffness_.innerIndexPtr();
    const double* value = stiffness_.valuePtr();
    const double* a = before_.a.data();
    const double* b = before_.b.data();
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, beta_.size(), 1024), [&](const auto& range) {
          for (std::size_t i = range.begin(); i < range.end(); ++i) {
            if (!frozen_.empty() && frozen_[i] != 0) {
              now_.a[i] = a[i];
              now_.b[i] = b[i];
              continue;
            }
            double la = 0.0, lb = 0.0;
            for (int k = outer[i]; k < outer[i + 1]; ++k) {
              la += value[k] * a[inner[k]];
              lb += value[k] * b[inner[k]];
            }
            const CellConstants& k = cell_constants_.empty() ? constants_ : cell_constants_[i];
            update_cell<M>(k, beta_[i], a[i], b[i], la, lb,
                           inverse_mass_[static_cast<Eigen::Index>(i)], dt, now_.a[i], now_.b[i]);
          }
        });
  }

  ReactionModel model_;
  CellConstants constants_;
  std::vector<CellConstants> cell_constants_;  ///< per cell, or empty: constants_ everywhere
  Eigen::SparseMatrix<double, Eigen::RowMajor> stiffness_;
  Eigen::VectorXd inverse_mass_;
  std::vector<double> beta_;
  std::vector<std::uint8_t> frozen_;
  Concentrations now_, before_;
  bool stepped_ = false;
};

}  // namespace

std::unique_ptr<StepperImpl> make_csr_stepper(const Reaction& reaction, const DiffusionOperator& op,
                                              const std::vector<double>& beta,
                                              const std::vector<std::uint8_t>& frozen,
                                              const std::vector<Reaction>& cells) {
  return std::make_unique<CsrStepper>(reaction, op, beta, frozen, cells);
}

}  // namespace texgen::surfaces::rd::detail
