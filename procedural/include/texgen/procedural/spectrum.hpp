#pragma once
/// \file
/// Lattice-artefact figures of a square map's power spectrum: a lattice noise that lines its
/// octaves up, or whose statistics follow its lattice, shows spikes at the lattice
/// frequencies and excess power along the axes; a stationary isotropic field shows neither.
///
/// The periodogram is |DFT|^2 / n^2 of the map (white noise of variance s^2 gives s^2 per
/// bin). The DFT treats the map as periodic: a map that does not wrap has jumps (and kinks)
/// at its borders whose spectrum is a cross of power along the axes that says nothing about
/// the texture, and that swamps the texture's own power wherever its spectrum falls faster
/// than 1/|k|^2 (a Gaussian random field with spectrum |k|^-4, cropped: axis ratio 225; 1.4
/// still after removing the border jumps with Moisan's periodic component). So by default the map
/// is first multiplied by a radial window that is 1 within n/4 of the centre and falls to 0
/// at n/2 with a C-infinity taper: no border, no cross, at the cost of smearing a spike over
/// a few bins (a planted spike keeps about a third of its raw peak ratio).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace texgen::procedural {

/// What the periodogram is taken of.
enum class Edges {
  taper,  ///< the map (minus its mean) times the radial window; the default
  raw,    ///< the map as it is
};

/// How the figures are measured; the defaults are those of issue 12.
struct SpectrumOptions {
  /// Rings 4 <= |k| <= 0.4 n (cycles per map edge); a ring is the bins whose |k| rounds to it.
  double min_radius = 4.0;
  double max_radius_fraction = 0.4;
  /// A ring counts when its median power exceeds floor_factor times the periodogram of
  /// uniform quantisation with this step (step^2 / 12 per bin): 16-bit by default.
  double quantisation_step = 1.0 / 65535.0;
  double floor_factor = 100.0;
  /// How the map's borders are dealt with (see the file comment).
  Edges edges = Edges::taper;
};

/// The figures of one map.
struct SpectrumFigures {
  /// The largest ratio, over the counted rings, of a ring's largest power to its median
  /// (a stationary isotropic 1024^2 field: about 18). 0 when no ring counts.
  double peak_ratio = 0.0;
  int peak_radius = 0;  ///< the ring of peak_ratio, cycles per map edge
  /// Mean ring-median-normalised power of the axis bins (kx = 0 or ky = 0) over that of all
  /// other bins, pooled over the counted rings (isotropic: 1). 0 when no ring counts.
  double axis_ratio = 0.0;
  int rings = 0;  ///< rings counted
};

/// Power periodogram of the n x n map (row-major, n a power of two), bin (kx, ky) at
/// [ky * n + kx] with frequencies wrapped (bin n - k is -k). Throws std::invalid_argument
/// when n is not a power of two >= 2 or the map's size is not n^2.
std::vector<double> periodogram(std::span<const float> map, std::size_t n,
                                Edges edges = Edges::taper);

/// The figures of the n x n map (see periodogram for the requirements).
SpectrumFigures measure_spectrum(std::span<const float> map, std::size_t n,
                                 const SpectrumOptions& options = {});

/// A stationary isotropic Gaussian random field on the n x n torus (n a power of two) with
/// power spectrum |k|^-exponent (0 at k = 0), unit variance: the reference the figures are
/// judged against (what a texture free of lattice artefacts looks like to them). Each bin's
/// complex amplitude is drawn from the seed, so the field is exactly periodic.
std::vector<float> power_law_field(std::size_t n, double exponent, std::uint64_t seed);

/// Relative luminance (Rec. 709 / sRGB primaries) of a linear RGB colour.
float luminance(const glm::vec3& linear_rgb);

}  // namespace texgen::procedural
