#include "rd_throughput.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include <tbb/task_arena.h>

#include "bench_timing.hpp"
#include "rd_reference_kernels.hpp"
#include "texgen/surfaces/reaction_diffusion/explicit_stepper.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"

namespace texgen::bench {
namespace {

using surfaces::rd::Concentrations;
using surfaces::rd::DiffusionOperator;
using surfaces::rd::ExplicitStepper;
using surfaces::rd::Reaction;
using surfaces::rd::StepKernel;

/// Seconds of CPU time the calling thread has used.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// interleaved_median_seconds() (bench_timing.hpp) that also takes each run's thread CPU
/// time: on a shared machine that excludes the time the thread waited for a core.
struct Medians {
  std::vector<double> wall, cpu;
};
Medians interleaved_medians(int repeats, const std::vector<std::function<void()>>& workloads,
                            const std::function<void()>& after_round) {
  for (const auto& work : workloads) work();
  clobber_memory();
  std::vector<std::vector<double>> wall(workloads.size()), cpu(workloads.size());
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t w = 0; w < workloads.size(); ++w) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = thread_cpu_seconds();
      workloads[w]();
      clobber_memory();
      cpu[w].push_back(thread_cpu_seconds() - cpu_start);
      wall[w].push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    if (after_round) after_round();
  }
  Medians out;
  for (std::size_t w = 0; w < workloads.size(); ++w) {
    out.wall.push_back(median(std::move(wall[w])));
    out.cpu.push_back(median(std::move(cpu[w])));
  }
  return out;
}

double relative_difference(const Concentrations& x, const Concentrations& y) {
  double worst = 0.0;
  for (std::size_t i = 0; i < x.a.size(); ++i) {
    worst = std::max({worst, std::abs(x.a[i] - y.a[i]) / (1.0 + std::abs(y.a[i])),
                      std::abs(x.b[i] - y.b[i]) / (1.0 + std::abs(y.b[i]))});
  }
  return worst;
}

double explicit_dt(const Reaction& r, const DiffusionOperator& op) {
  // Half the explicit limit with a reaction stiffness of 1: stable, well within the limit.
  return 0.5 * 2.0 / (std::max(r.diffusion_a, r.diffusion_b) * op.max_eigenvalue + 1.0);
}

/// Times the library kernel (and the generic CSR one) against `reference_step` on one thread.
template <class ReferenceStep>
RdThroughput measure(const Reaction& r, const DiffusionOperator& op,
                     const std::vector<double>& beta, const Concentrations& start, long steps,
                     int repeats, const std::function<void()>& after_round,
                     ReferenceStep&& reference_step) {
  RdThroughput out;
  out.cells = start.a.size();
  out.steps = steps;
  const double dt = explicit_dt(r, op);
  tbb::task_arena one(1);
  one.execute([&] {
    ExplicitStepper fast(r, op, beta, {}, StepKernel::automatic);
    ExplicitStepper csr(r, op, beta, {}, StepKernel::csr);
    out.kernel = fast.kernel();
    // Each workload carries on from where its last run stopped (no reload inside the timing).
    fast.load(start);
    csr.load(start);
    Concentrations x = start, y = start;
    auto reference_run = [&] {
      for (long s = 0; s < steps; ++s) {
        reference_step(dt, x, y);
        std::swap(x, y);
      }
      do_not_optimize(x.a[0]);
    };
    const std::vector<std::function<void()>> workloads = {
        [&] { fast.advance(dt, steps); },
        reference_run,
        [&] { csr.advance(dt, steps); },
    };
    const Medians seconds = interleaved_medians(repeats, workloads, after_round);
    const double updates = static_cast<double>(out.cells) * static_cast<double>(steps);
    out.updates_per_second = updates / seconds.wall[0];
    out.reference_updates_per_second = updates / seconds.wall[1];
    out.csr_updates_per_second = updates / seconds.wall[2];
    out.cpu_updates_per_second = updates / seconds.cpu[0];
    out.cpu_reference_updates_per_second = updates / seconds.cpu[1];
    // The same `steps` from the same start, compared.
    fast.load(start);
    fast.advance(dt, steps);
    x = start;
    reference_run();
    Concentrations result;
    fast.store(result);
    out.max_relative_difference = relative_difference(result, x);
  });
  return out;
}

}  // namespace

RdThroughput measure_grid_throughput(int n, long steps, int repeats,
                                     const std::function<void()>& after_round) {
  const surfaces::rd::System system = surfaces::rd::make_system("gray-scott", {}, 1);
  const Reaction& r = system.first;
  const DiffusionOperator op = surfaces::rd::periodic_grid_operator(n, 1.0);
  std::vector<Eigen::Vector3d> positions;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) positions.emplace_back(i + 0.5, j + 0.5, 0.0);
  }
  std::vector<double> beta;
  const Concentrations start =
      surfaces::rd::initial_state(r, 1, positions, static_cast<double>(n) * n, beta);
  return measure(r, op, beta, start, steps, repeats, after_round,
                 [&](double dt, const Concentrations& in, Concentrations& out) {
                   reference_grid_step(r, n, 1.0, dt, in, out);
                 });
}

RdThroughput measure_mesh_throughput(const DiffusionOperator& op,
                                     const std::vector<Eigen::Vector3d>& positions, long steps,
                                     int repeats, const std::function<void()>& after_round) {
  const surfaces::rd::System system = surfaces::rd::make_system("spots", {}, 1);
  const Reaction& r = system.first;
  std::vector<double> beta;
  const Concentrations start = surfaces::rd::initial_state(r, 1, positions, op.mass.sum(), beta);
  return measure(r, op, beta, start, steps, repeats, after_round,
                 [&](double dt, const Concentrations& in, Concentrations& out) {
                   reference_csr_step(r, op, beta, dt, in, out);
                 });
}

}  // namespace texgen::bench
