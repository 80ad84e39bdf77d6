#include "texgen/synthesis/plane/synthesize.hpp"

#include <algorithm>
#include <chrono>

#include "exemplar_stack.hpp"
#include "level_grid.hpp"
#include "option_checks.hpp"
#include "search.hpp"
#include "texgen/core/error.hpp"
#include "texgen/synthesis/exemplar/exemplar_checks.hpp"
#include "upsample.hpp"
#include "vote.hpp"

namespace texgen::synthesis {
namespace {

void check_range(const std::string& name, double value, double low, double high) {
  detail::check_option_range("synthesis", name, value, low, high);
}

int level_count(const Exemplar& exemplar, const PlaneOptions& options) {
  const int radius = options.neighbourhood / 2;
  const int most = plane::max_stack_levels(exemplar, radius);
  int levels = options.levels > 0 ? std::min(options.levels, most) : most;
  // The coarsest output must still be a few neighbourhoods wide.
  while (levels > 1 &&
         std::min(options.width, options.height) >> (levels - 1) < options.neighbourhood)
    --levels;
  return levels;
}

int level_iterations(const PlaneOptions& options, int level, int levels) {
  return level == levels - 1 ? 2 * options.iterations : options.iterations;
}

int level_size(int full, int level) {
  return (full + (1 << level) - 1) >> level;
}

}  // namespace

void to_json(nlohmann::json& out, const PlaneReport& report) {
  out = {{"levels", report.levels},
         {"level_width", report.level_width},
         {"level_iterations", report.level_iterations},
         {"seconds", report.seconds},
         {"warnings", report.warnings}};
}

void check_plane_options(const Exemplar& exemplar, const PlaneOptions& options) {
  check_range("width", options.width, 1, 16384);
  check_range("height", options.height, 1, 16384);
  check_range("levels", options.levels, 0, 8);
  check_range("iterations", options.iterations, 1, 32);
  check_range("jitter", options.jitter, 0, 8);
  check_range("jitter_block", options.jitter_block, 1, 64);
  check_range("occurrence_weight", options.occurrence_weight, 0.0, 10.0);
  check_range("max_copy_area", options.max_copy_area, 0.0, 1e6);
  check_range("copy_weight", options.copy_weight, 0.0, 100.0);
  detail::check_neighbourhood("synthesis", exemplar, options.neighbourhood);
}

int plane_passes(const Exemplar& exemplar, const PlaneOptions& options) {
  const int levels = level_count(exemplar, options);
  int passes = 0;
  for (int level = 0; level < levels; ++level) passes += level_iterations(options, level, levels);
  return passes;
}

PlaneSynthesis synthesize_plane(const Exemplar& exemplar, const PlaneOptions& options,
                                core::Progress& progress) {
  check_plane_options(exemplar, options);
  const auto start = std::chrono::steady_clock::now();
  const int radius = options.neighbourhood / 2;
  const int levels = level_count(exemplar, options);
  PlaneSynthesis result;
  result.report.levels = levels;
  result.report.level_width.resize(static_cast<std::size_t>(levels));
  result.report.level_iterations.resize(static_cast<std::size_t>(levels));

  plane::LevelGrid grid;
  plane::SearchBuffers search_buffers;
  plane::VoteBuffers vote_buffers;
  for (int level = levels - 1; level >= 0; --level) {
    const plane::StackLevel stack = plane::build_stack_level(exemplar, level, radius);
    const int width = level_size(options.width, level), height = level_size(options.height, level);
    if (level == levels - 1) {
      grid = plane::random_start(stack, width, height, options.seed);
    } else {
      plane::JitterControls jitter;
      jitter.seed = options.seed;
      jitter.stream = 0x717E5ULL + static_cast<std::uint64_t>(level);
      jitter.amplitude = options.jitter;
      jitter.block = options.jitter_block;
      grid = plane::upsample(grid, stack, width, height, jitter);
    }
    const int passes = level_iterations(options, level, levels);
    for (int pass = 0; pass < passes; ++pass) {
      plane::SearchControls search;
      search.seed = options.seed;
      search.stream = static_cast<std::uint64_t>(level) * 1000 + static_cast<std::uint64_t>(pass);
      search.occurrence_weight = options.occurrence_weight;
      const double cap = options.max_copy_area / static_cast<double>(1 << (2 * level));
      search.max_copy_area = cap >= 16.0 ? cap : 0.0;
      search.copy_weight = options.copy_weight;
      plane::search_pass(stack, grid, search, search_buffers);
      plane::vote_pass(stack, grid, vote_buffers);
      progress.advance(1);
    }
    result.report.level_width[static_cast<std::size_t>(level)] = width;
    result.report.level_iterations[static_cast<std::size_t>(level)] = passes;
  }
  result.map.width = grid.width;
  result.map.height = grid.height;
  result.map.texel = std::move(grid.coord);
  result.report.warnings = exemplar_warnings(exemplar, options.neighbourhood);
  result.report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace texgen::synthesis
