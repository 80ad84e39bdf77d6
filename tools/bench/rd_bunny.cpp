#include "rd_bunny.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

#include "bench_timing.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/repair.hpp"
#include "texgen/surfaces/remesh/remesh.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::bench {
namespace {

surfaces::SurfaceMesh load(const std::string& path) {
  surfaces::SurfaceMesh mesh = surfaces::import_mesh(path);
  surfaces::repair(mesh, surfaces::TexturedMeshOptions{}.repair);
  return mesh;
}

/// Seconds of CPU time the process has used (all threads).
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

RdSpotsRun run_spots_on_mesh(const std::string& path, int threads, int repeats) {
  const surfaces::SurfaceMesh mesh = load(path);
  const surfaces::rd::System system = surfaces::rd::make_system("spots", {}, 1);
  RdSpotsRun run;
  std::vector<double> seconds, cpu_seconds;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    const surfaces::rd::MeshPattern grown =
        surfaces::rd::grow_on_mesh(mesh, system, threads, core::Progress::silent());
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cpu_seconds.push_back(process_cpu_seconds() - cpu_start);
    run.simulate_seconds = grown.pattern.stages.back().seconds;
    run.predicted_spots = surfaces::rd::predicted_spot_count(grown);
    run.measured_spots = surfaces::rd::count_mesh_regions(grown, 0.5f);
    run.report = grown.to_json();
  }
  run.seconds = median(seconds);
  run.cpu_seconds = median(cpu_seconds);
  return run;
}

RdMeshDomain remeshed_domain(const std::string& path, double vertices) {
  const surfaces::SurfaceMesh mesh = load(path);
  const surfaces::rd::System system = surfaces::rd::make_system("spots", {}, 1);
  const surfaces::ObjectFrame frame = surfaces::unit_object_frame(mesh);
  const double pattern_per_object = system.domain * frame.scale;
  // estimated_remesh_vertices() scales as 1/h²: one probe gives the edge for `vertices`.
  const double probe = 0.01 / frame.scale;
  const double h =
      probe * std::sqrt(surfaces::estimated_remesh_vertices(mesh.mesh, probe) / vertices);
  const surfaces::RemeshResult remeshed = surfaces::remesh_to_edge_length(mesh.mesh, h);
  RdMeshDomain domain;
  domain.op = surfaces::rd::mesh_diffusion_operator(remeshed.mesh, pattern_per_object);
  domain.positions = surfaces::rd::pattern_positions(remeshed.mesh, pattern_per_object);
  return domain;
}

}  // namespace texgen::bench
