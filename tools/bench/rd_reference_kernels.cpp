#include "rd_reference_kernels.hpp"

#include <algorithm>

namespace texgen::bench {

void reference_grid_step(const surfaces::rd::Reaction& r, int n, double h, double dt,
                         const surfaces::rd::Concentrations& in,
                         surfaces::rd::Concentrations& out) {
  const double* a = in.a.data();
  const double* b = in.b.data();
  double* next_a = out.a.data();
  double* next_b = out.b.data();
  const double inverse_h2 = 1.0 / (h * h);
  for (int j = 0; j < n; ++j) {
    const int south = (j + n - 1) % n, north = (j + 1) % n;
    for (int i = 0; i < n; ++i) {
      const int west = i == 0 ? n - 1 : i - 1, east = i == n - 1 ? 0 : i + 1;
      const int c = j * n + i;
      const double la =
          (a[south * n + i] + a[j * n + west] + a[j * n + east] + a[north * n + i] - 4.0 * a[c]) *
          inverse_h2;
      const double lb =
          (b[south * n + i] + b[j * n + west] + b[j * n + east] + b[north * n + i] - 4.0 * b[c]) *
          inverse_h2;
      const double ab2 = a[c] * b[c] * b[c];
      const double da = -ab2 + r.feed * (1.0 - a[c]) + r.diffusion_a * la;
      const double db = ab2 - (r.feed + r.kill) * b[c] + r.diffusion_b * lb;
      next_a[c] = std::max(a[c] + dt * da, 0.0);
      next_b[c] = std::max(b[c] + dt * db, 0.0);
    }
  }
}

void reference_csr_step(const surfaces::rd::Reaction& r, const surfaces::rd::DiffusionOperator& op,
                        const std::vector<double>& beta, double dt,
                        const surfaces::rd::Concentrations& in, surfaces::rd::Concentrations& out) {
  const int* outer = op.stiffness.outerIndexPtr();
  const int* inner = op.stiffness.innerIndexPtr();
  const double* value = op.stiffness.valuePtr();
  const double* a = in.a.data();
  const double* b = in.b.data();
  const auto rows = static_cast<int>(op.stiffness.rows());
  for (int i = 0; i < rows; ++i) {
    double la = 0.0, lb = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      la += value[k] * a[inner[k]];
      lb += value[k] * b[inner[k]];
    }
    const double inverse_mass = 1.0 / op.mass[i];
    const double da = r.rate * (16.0 - a[i] * b[i]) + r.diffusion_a * la * inverse_mass;
    const double db = r.rate * (a[i] * b[i] - b[i] - beta[i]) + r.diffusion_b * lb * inverse_mass;
    out.a[i] = std::max(a[i] + dt * da, 0.0);
    out.b[i] = std::max(b[i] + dt * db, 0.0);
  }
}

}  // namespace texgen::bench
