#pragma once
// From one stack level to the next finer: every coarse texel becomes 2x2 finer texels whose
// coordinates step by the finer spacing (Lefebvre & Hoppe 2005), then blocks of texels are
// jittered by a random whole offset, which breaks long verbatim runs into pieces the next
// passes stitch coherently.

#include <cstdint>

#include "exemplar_stack.hpp"
#include "level_grid.hpp"

namespace texgen::synthesis::plane {

struct JitterControls {
  std::uint64_t seed = 1;
  std::uint64_t stream = 0;
  int amplitude = 0;  ///< largest offset, in finer-level texels (times the spacing)
  int block = 8;      ///< edge of a jittered block, in finer-level texels
};

/// The finer grid (width x height) initialised from `coarse`; nearest = the coherent guess.
LevelGrid upsample(const LevelGrid& coarse, const StackLevel& finer, int width, int height,
                   const JitterControls& jitter);

/// The coarsest grid: uniformly random exemplar texels.
LevelGrid random_start(const StackLevel& level, int width, int height, std::uint64_t seed);

}  // namespace texgen::synthesis::plane
