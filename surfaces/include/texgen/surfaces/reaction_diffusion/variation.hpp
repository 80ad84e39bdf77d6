#pragma once
/// \file
/// Reaction parameters that vary over the domain (Turk grew larger spots where the animal is
/// larger): a parameter's value runs linearly from `low` to `high` as its source goes from
/// 0 to 1 over the cells. Sources:
/// - "height": the position along an object axis, 0 at the lowest cell, 1 at the highest;
/// - "curvature": the mean curvature's magnitude (meshes only), 0 at the 5th percentile of
///   the cells, 1 at the 95th (clamped between);
/// - "map": a greyscale image (the mean of its colour channels, or its only grey one, 0..1), over
/// the tile
///   in 2D (the image's top row at the top of the texture, wrapping) or, on meshes, projected
///   along an object axis over the mesh's bounding box (default z: x right, y up).
/// Given in a preset or `--set` as an object, e.g. {"from": "height", "axis": "y", "low": 12.05,
/// "high": 12.4}, {"from": "map", "file": "m.png", "low": 0.01, "high": 0.03}, or in short as a
/// string "LOW..HIGH@height[:AXIS]", "LOW..HIGH@curvature", "LOW..HIGH@map:FILE".
/// Varying parameters: the reaction's (rate, beta, beta_jitter, diffusion_a, diffusion_b,
/// kappa, sigma, nu, feed, kill, second_rate).

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "texgen/procedural/parameters.hpp"

namespace texgen::surfaces::rd {

struct Reaction;

/// Where a varying parameter takes its per-cell value from.
enum class VariationSource { height, curvature, map };

/// One parameter varying over the domain.
struct ParameterVariation {
  std::string parameter;  ///< e.g. "beta", "second_rate"
  VariationSource source = VariationSource::height;
  double low = 0.0;   ///< the value where the source reads 0
  double high = 0.0;  ///< the value where the source reads 1
  int axis = 1;       ///< height: the axis measured (0 x, 1 y, 2 z); map on meshes: projected along
  std::string file;   ///< map: the greyscale image
  nlohmann::json to_json() const;
};

/// True when `name` is a reaction parameter that may vary.
bool may_vary(const std::string& name);

/// The value of reaction parameter `name` (one that may_vary()) in `reaction`; "second_rate"
/// reads the rate (of a cascade's second stage).
double reaction_parameter(const Reaction& reaction, const std::string& name);

/// Reads a variation of parameter `name` from its JSON value (object or short string); returns
/// false when `value` is a plain value (a number: not varying). Throws core::Error naming the
/// parameter for a malformed variation, an unknown source or axis, or a missing map file.
/// `low` and `high` are range-checked by the caller.
bool parse_variation(const std::string& name, const nlohmann::json& value, ParameterVariation& out);

/// What a domain supplies for the sources.
struct VariationDomain {
  const std::vector<Eigen::Vector3d>* positions = nullptr;  ///< cells, pattern units
  std::vector<double> mean_curvature;  ///< per cell |H| (meshes), empty on a grid
  double tile = 0.0;                   ///< > 0: a periodic grid over [0, tile)², pattern units
};

/// The source's value in [0, 1] per cell. Throws core::Error for curvature on a grid or an
/// unreadable map.
std::vector<double> variation_weights(const ParameterVariation& variation,
                                      const VariationDomain& domain);

/// `base` with the variations' values at every cell (`second_stage`: a cascade's second
/// stage, where "second_rate" sets the rate and "rate" does not apply). Empty when no
/// variation applies to the stage.
std::vector<Reaction> cell_reactions(const Reaction& base,
                                     const std::vector<ParameterVariation>& variations,
                                     const VariationDomain& domain, bool second_stage);

/// `base` at every corner of the variations' ranges (2^n reactions for n variations that
/// apply to the stage; just `base` when none): the extremes the stability analysis and the
/// resolution must hold for.
std::vector<Reaction> extreme_reactions(const Reaction& base,
                                        const std::vector<ParameterVariation>& variations,
                                        bool second_stage);

}  // namespace texgen::surfaces::rd
