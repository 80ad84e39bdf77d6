#pragma once
/// \file
/// Reaction-diffusion on a periodic square grid (2D, tileable: the pattern wraps exactly),
/// and the field that samples it over a texture tile.

#include <memory>
#include <vector>

#include "texgen/core/field.hpp"
#include "texgen/surfaces/reaction_diffusion/pattern.hpp"

namespace texgen::surfaces::rd {

/// The 5-point Laplacian of an n × n periodic grid of spacing h (pattern units): L has 1 for
/// each of the 4 neighbours and -4 on the diagonal, M = h², λmax = 8 / h², and
/// periodic_grid = {n, h} (so simulate() steps it with the SIMD stencil kernel when n ≥ 3).
/// Cell (i, j) is index j·n + i, centred at ((i + 0.5)·h, (j + 0.5)·h).
DiffusionOperator periodic_grid_operator(int n, double h);

/// The anisotropic diffusion ∇·(T∇u) of an n × n periodic grid of spacing h, with the
/// constant tensor T = anisotropy·d dᵀ + (I - d dᵀ), d = (cos angle, sin angle) (radians,
/// counter-clockwise from +x): Selling's decomposition of T over an obtuse superbase gives
/// three lattice offsets with non-negative weights (a monotone, consistent stencil of 7
/// cells whatever the angle; offsets grow to about sqrt(anisotropy) cells). M = h², λmax by
/// Gershgorin; simulate() steps it by the sparse kernels (no periodic_grid shape).
/// anisotropy = 1 gives the 5-point operator's values.
DiffusionOperator periodic_anisotropic_grid_operator(int n, double h, double anisotropy,
                                                     double angle);

/// A pattern grown on a periodic grid.
struct GridPattern {
  int cells = 0;         ///< grid edge in cells
  double spacing = 0.0;  ///< cell edge, pattern units
  GrownPattern pattern;
};

/// Cells per side grow_on_grid() gives `system`: ceil(domain · edges_per_wavelength / λ),
/// at least 8. Throws core::Error when that exceeds 4096.
int planned_grid_cells(const System& system);

/// Grows `system` on a periodic square of `system.domain` pattern units with
/// ceil(domain · edges_per_wavelength / λ) cells per side (at least 8; `cells` > 0
/// overrides); with system.anisotropy > 1 the diffusion follows system.angle
/// (periodic_anisotropic_grid_operator). Throws core::Error when that exceeds 4096 cells per
/// side.
GridPattern grow_on_grid(const System& system, int threads, core::Progress& progress,
                         int cells = 0);

/// The field of a grid pattern over a tile of `extent` object units in x and y (periodic
/// with that period): t by periodic Catmull-Rom interpolation, colour = the system's ramp,
/// height = height_amplitude · (2t - 1), with its analytic gradient.
std::unique_ptr<core::Field> make_grid_field(const GridPattern& grid, const System& system,
                                             double extent);

/// Number of 4-connected regions (wrapping around the periodic edges) of cells whose t is
/// above `level`: the spot count of a spot pattern.
int count_periodic_regions(const GridPattern& grid, float level);

}  // namespace texgen::surfaces::rd
