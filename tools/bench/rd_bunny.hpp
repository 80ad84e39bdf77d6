#pragma once
/// \file
/// `texgen bench rd`'s mesh figures: Turk's spots grown on a real mesh (the Stanford bunny)
/// to steady state, timed, with the spot count against linear theory; and the ~100k-vertex
/// simulation mesh of the same surface the mesh throughput is measured on.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/surfaces/reaction_diffusion/mesh.hpp"

namespace texgen::bench {

/// One growth of the "spots" system (its defaults, seed 1) on a mesh.
struct RdSpotsRun {
  double seconds = 0.0;           ///< wall time of grow_on_mesh (remesh, operator, growth)
  double simulate_seconds = 0.0;  ///< of which stepping
  double cpu_seconds = 0.0;       ///< CPU time of the process, all threads, during the run
  double predicted_spots = 0.0;   ///< predicted_spot_count()
  int measured_spots = 0;         ///< count_mesh_regions(t > 0.5)
  nlohmann::json report;          ///< MeshPattern::to_json()
};

/// Grows spots on the mesh file `path` (repaired as `texgen rd` does) on `threads` threads,
/// `repeats` times (≥ 1); seconds and cpu_seconds are medians, the rest from the last run.
RdSpotsRun run_spots_on_mesh(const std::string& path, int threads, int repeats);

/// The surface of `path`, remeshed to about `vertices` vertices, as a diffusion operator in
/// the "spots" system's pattern units, with its vertex positions.
struct RdMeshDomain {
  surfaces::rd::DiffusionOperator op;
  std::vector<Eigen::Vector3d> positions;
};
RdMeshDomain remeshed_domain(const std::string& path, double vertices);

}  // namespace texgen::bench
