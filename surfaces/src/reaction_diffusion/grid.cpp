// The periodic grid domain: its operator, growing a system on it, its field, spot counts.

#include "texgen/surfaces/reaction_diffusion/grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>

#include "texgen/core/error.hpp"

namespace texgen::surfaces::rd {
namespace {

constexpr int kMaxCells = 4096;

int wrap(int i, int n) {
  return ((i % n) + n) % n;
}

/// Catmull-Rom weights and their derivatives at fraction f of the middle interval.
void catmull_rom(double f, double w[4], double dw[4]) {
  const double f2 = f * f, f3 = f2 * f;
  w[0] = 0.5 * (-f3 + 2 * f2 - f);
  w[1] = 0.5 * (3 * f3 - 5 * f2 + 2);
  w[2] = 0.5 * (-3 * f3 + 4 * f2 + f);
  w[3] = 0.5 * (f3 - f2);
  dw[0] = 0.5 * (-3 * f2 + 4 * f - 1);
  dw[1] = 0.5 * (9 * f2 - 10 * f);
  dw[2] = 0.5 * (-9 * f2 + 8 * f + 1);
  dw[3] = 0.5 * (3 * f2 - 2 * f);
}

class GridField final : public core::Field {
 public:
  GridField(const GridPattern& grid, const System& system, double extent)
      : n_(grid.cells),
        t_(grid.pattern.t),
        ramp_(system.color_ramp),
        amplitude_(static_cast<float>(system.height_amplitude)),
        extent_(extent),
        name_("rd:" + system.name),
        parameters_(system.parameters) {
    parameters_["grid_cells"] = grid.cells;
    parameters_["tile_extent"] = extent;
  }

  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    for (std::size_t s = 0; s < samples.size(); ++s) {
      // Cell centres sit at (i + 0.5) / n of the tile.
      const double gx = samples[s].position.x / extent_ * n_ - 0.5;
      const double gy = samples[s].position.y / extent_ * n_ - 0.5;
      const double fx = std::floor(gx), fy = std::floor(gy);
      double wx[4], dwx[4], wy[4], dwy[4];
      catmull_rom(gx - fx, wx, dwx);
      catmull_rom(gy - fy, wy, dwy);
      const int ix = wrap(static_cast<int>(std::fmod(fx, n_)), n_);
      const int iy = wrap(static_cast<int>(std::fmod(fy, n_)), n_);
      double t = 0.0, tx = 0.0, ty = 0.0;
      for (int j = 0; j < 4; ++j) {
        const float* row = &t_[static_cast<std::size_t>(wrap(iy + j - 1, n_)) * n_];
        double r = 0.0, rx = 0.0;
        for (int i = 0; i < 4; ++i) {
          const double v = row[wrap(ix + i - 1, n_)];
          r += wx[i] * v;
          rx += dwx[i] * v;
        }
        t += wy[j] * r;
        tx += wy[j] * rx;
        ty += dwy[j] * r;
      }
      core::FieldSample& o = out[s];
      const bool clamped = t < 0.0 || t > 1.0;
      t = std::clamp(t, 0.0, 1.0);
      o.color = ramp_.evaluate(static_cast<float>(t));
      o.height = amplitude_ * static_cast<float>(2.0 * t - 1.0);
      const double scale = clamped ? 0.0 : 2.0 * static_cast<double>(amplitude_) * n_ / extent_;
      o.height_gradient =
          glm::vec3(static_cast<float>(scale * tx), static_cast<float>(scale * ty), 0.0f);
    }
  }
  float height_amplitude() const override { return amplitude_; }
  std::string generator() const override { return name_; }
  nlohmann::json parameters() const override { return parameters_; }

 private:
  int n_;
  std::vector<float> t_;
  procedural::ColorRamp ramp_;
  float amplitude_;
  double extent_;
  std::string name_;
  nlohmann::json parameters_;
};

}  // namespace

DiffusionOperator periodic_grid_operator(int n, double h) {
  DiffusionOperator op;
  const Eigen::Index cells = static_cast<Eigen::Index>(n) * n;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(cells) * 5);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Index c = static_cast<Eigen::Index>(j) * n + i;
      entries.emplace_back(c, c, -4.0);
      entries.emplace_back(c, static_cast<Eigen::Index>(j) * n + wrap(i + 1, n), 1.0);
      entries.emplace_back(c, static_cast<Eigen::Index>(j) * n + wrap(i - 1, n), 1.0);
      entries.emplace_back(c, static_cast<Eigen::Index>(wrap(j + 1, n)) * n + i, 1.0);
      entries.emplace_back(c, static_cast<Eigen::Index>(wrap(j - 1, n)) * n + i, 1.0);
    }
  }
  op.stiffness.resize(cells, cells);
  op.stiffness.setFromTriplets(entries.begin(), entries.end());  // n < 3 sums duplicates
  op.mass = Eigen::VectorXd::Constant(cells, h * h);
  op.max_eigenvalue = 8.0 / (h * h);
  op.periodic_grid = {n, h};
  return op;
}

DiffusionOperator periodic_anisotropic_grid_operator(int n, double h, double anisotropy,
                                                     double angle) {
  const double c = std::cos(angle), s = std::sin(angle), extra = anisotropy - 1.0;
  const Eigen::Matrix2d tensor{{1.0 + extra * c * c, extra * c * s},
                               {extra * c * s, 1.0 + extra * s * s}};
  // Selling's decomposition (Fehrenbach & Mirebeau 2014): reduce a superbase b0 + b1 + b2 = 0
  // of Z² until it is obtuse for T (bᵢ·T bⱼ ≤ 0, i ≠ j); then T = Σₖ ρₖ eₖ eₖᵀ with
  // ρₖ = -bᵢ·T bⱼ ≥ 0 and eₖ = bₖ⊥, so ∇·(T∇u) = Σₖ ρₖ (u(x + h eₖ) - 2u + u(x - h eₖ)) / h²:
  // non-negative weights (monotone: no grid-locked artefacts, whatever the angle) and
  // consistent, with offsets of length up to about sqrt(anisotropy).
  std::array<Eigen::Vector2i, 3> b{Eigen::Vector2i(1, 0), Eigen::Vector2i(0, 1),
                                   Eigen::Vector2i(-1, -1)};
  auto dot = [&](const Eigen::Vector2i& u, const Eigen::Vector2i& v) {
    return u.cast<double>().dot(tensor * v.cast<double>());
  };
  for (int guard = 0; guard < 1000; ++guard) {
    bool obtuse = true;
    for (int i = 0; i < 3 && obtuse; ++i) {
      for (int j = i + 1; j < 3 && obtuse; ++j) {
        if (dot(b[i], b[j]) > 1e-12) {
          const int k = 3 - i - j;
          const Eigen::Vector2i bi = b[i], bj = b[j];
          b[i] = -bi;
          b[j] = bj;
          b[k] = bi - bj;
          obtuse = false;
        }
      }
    }
    if (obtuse) break;
  }
  DiffusionOperator op;
  const Eigen::Index cells = static_cast<Eigen::Index>(n) * n;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(cells) * 7);
  double weight_sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double rho = std::max(0.0, -dot(b[i], b[j]));
    if (!(rho > 0.0)) continue;
    weight_sum += rho;
    const Eigen::Vector2i e(-b[k].y(), b[k].x());
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const Eigen::Index cell = static_cast<Eigen::Index>(y) * n + x;
        for (const int sign : {1, -1}) {
          const Eigen::Index other =
              static_cast<Eigen::Index>(wrap(y + sign * e.y(), n)) * n + wrap(x + sign * e.x(), n);
          entries.emplace_back(cell, other, rho);
          entries.emplace_back(cell, cell, -rho);
        }
      }
    }
  }
  op.stiffness.resize(cells, cells);
  op.stiffness.setFromTriplets(entries.begin(), entries.end());
  op.mass = Eigen::VectorXd::Constant(cells, h * h);
  // Gershgorin: |diagonal| + Σ |off-diagonal| = 4 Σ ρ per row, over the mass.
  op.max_eigenvalue = 4.0 * weight_sum / (h * h);
  return op;
}

int planned_grid_cells(const System& system) {
  const double wavelength = resolution_wavelength(system);
  const double wanted = std::ceil(system.domain * system.edges_per_wavelength / wavelength);
  if (!(wanted <= kMaxCells)) {
    throw core::Error("rd:" + system.name + " grid",
                      "the domain of " + std::to_string(system.domain) + " pattern units holds " +
                          std::to_string(system.domain / wavelength) +
                          " wavelengths and would need " + std::to_string(wanted) +
                          " cells per side (at most " + std::to_string(kMaxCells) +
                          "); lower domain or edges_per_wavelength");
  }
  return std::max(8, static_cast<int>(wanted));
}

GridPattern grow_on_grid(const System& system, int threads, core::Progress& progress, int cells) {
  if (cells <= 0) cells = planned_grid_cells(system);
  GridPattern grid;
  grid.cells = cells;
  grid.spacing = system.domain / cells;
  const DiffusionOperator op =
      system.anisotropy == 1.0
          ? periodic_grid_operator(cells, grid.spacing)
          : periodic_anisotropic_grid_operator(cells, grid.spacing, system.anisotropy,
                                               system.angle * std::numbers::pi / 180.0);
  std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(cells) * cells);
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      positions[static_cast<std::size_t>(j) * cells + i] =
          Eigen::Vector3d((i + 0.5) * grid.spacing, (j + 0.5) * grid.spacing, 0.0);
    }
  }
  grid.pattern = grow_pattern(system, op, positions, threads, progress, {}, system.domain);
  return grid;
}

std::unique_ptr<core::Field> make_grid_field(const GridPattern& grid, const System& system,
                                             double extent) {
  return std::make_unique<GridField>(grid, system, extent);
}

int count_periodic_regions(const GridPattern& grid, float level) {
  const int n = grid.cells;
  std::vector<int> parent(static_cast<std::size_t>(n) * n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const auto& t = grid.pattern.t;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int c = j * n + i;
      if (t[c] <= level) continue;
      for (const int other : {j * n + wrap(i + 1, n), wrap(j + 1, n) * n + i}) {
        if (t[other] > level) parent[find(c)] = find(other);
      }
    }
  }
  int regions = 0;
  for (int c = 0; c < n * n; ++c) regions += (t[c] > level && find(c) == c) ? 1 : 0;
  return regions;
}

}  // namespace texgen::surfaces::rd
