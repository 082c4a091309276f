#pragma once
// Latency of a planner as a benchmark (issue 10; docs/speed.md): run one
// planner N times on one mission and report the percentiles of its wall time
// and model time with its success rate; and the wall-versus-model sweep over
// random genomes that checks the model time of docs/programmer.md against the
// wall clock. `evoprog bench latency` and bench/bench_wall_model.cpp call it.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "evoprog/api/plan.hpp"
#include "evoprog/evaluation/cost_model.hpp"

namespace evoprog {

/// The q-quantile (q in [0, 1]) of `values` by the nearest-rank rule (0 when empty).
double percentile(std::vector<double> values, double q);

/// How to measure a planner's latency.
struct LatencyOptions {
  int runs = 100;  ///< plans, with user seeds first_seed .. first_seed + runs - 1
  std::uint64_t first_seed = 1;
  PlanBudget budget{};  ///< e.g. a hard deadline (PlanBudget::deadline_s)
  /// Untimed runs first (seed first_seed - 1, - 2, ...): a program that plans
  /// in flight has planned before, its pages faulted in and its caches warm;
  /// the first run of a process is not what it pays per replan (docs/speed.md).
  int warmup = 1;
};

/// The percentiles of N runs of one planner on one mission.
struct LatencyReport {
  int runs = 0;
  double wall_p50_s = 0, wall_p90_s = 0, wall_p99_s = 0, wall_max_s = 0;
  double model_p50_s = 0, model_p90_s = 0, model_p99_s = 0, model_max_s = 0;
  /// CPU time of the planning thread (less sensitive than wall time to a loaded machine).
  double cpu_p50_s = 0, cpu_p99_s = 0;
  double success_rate = 0;  ///< share of runs whose path is a success (paper section V.B)
  /// Share of runs that are a success and whose path crosses no no-fly zone
  /// with a segment (the suites' strict rule, docs/bench.md).
  double strict_success_rate = 0;
  int failures = 0;  ///< runs whose path is not a success
  /// Of the failed runs, how many violate each constraint (climb, glide,
  /// min_height, no_fly, range, in Constraints::as_array's order); a run that
  /// violates two counts under both. What a planner fails on, at a glance.
  std::array<int, 5> failed_by{};
  double mean_evaluations = 0;
  int deadline_stops = 0;  ///< runs that ended at the hard deadline
  /// F of the returned paths (the weighted objectives, paper eq. `fitness`):
  /// mean and median over all runs, and the mean over the successful ones (0
  /// when none succeeded), so that two planners of the same SR compare on
  /// what their paths cost.
  double fitness_mean = 0, fitness_median = 0, success_fitness_mean = 0;
  std::vector<double> wall_s, model_s, cpu_s, fitness;  ///< per run, in seed order
};

/// Plans `options.runs` times through plan() (api/plan.hpp) and summarises.
LatencyReport measure_latency(const ResolvedPlanner& planner, const std::shared_ptr<const CostModel>& cost,
                              const LatencyOptions& options);

/// One genome of the wall-versus-model sweep.
struct WallModelRow {
  std::uint64_t genome = 0;
  std::string scenario;
  double wall_median_s = 0, model_median_s = 0;
  double ratio = 0;  ///< wall_median_s / model_median_s
  double mean_evaluations = 0;
  /// The machine's speed when the row was measured: wall_model_probe() taken
  /// just before the genome's rows (0 without WallModelOptions::probe).
  double probe_ratio = 0;
};

/// How the sweep runs each genome: under the model clock, ended at
/// `model_seconds` of model time (an EndingOverride), `runs` seeds each.
struct WallModelOptions {
  int genomes = 200;
  std::uint64_t seed = 1;  ///< draws the random genomes
  int runs = 3;
  double model_seconds = 0.01;
  /// Time wall_model_probe() before each genome, so that a reader can take out
  /// the drift of a machine whose speed changes during the sweep (a shared VM).
  bool probe = true;
  /// The rates of the planners' model clock: the reference's, or this
  /// machine's from calibrate() (planner/calibration.hpp), as `evolve
  /// --calibrate` writes them into a planner file.
  ModelRates rates;
};

/// The wall time over the model time of a fixed workload (the on-board GA for
/// 30 generations on the default scenario, the median of 3 runs): how fast the
/// machine runs now against the reference rates. About 10 ms.
double wall_model_probe();

/// The rows' ratios with the machine's drift taken out: each ratio times the
/// sweep's median probe ratio over the row's own (the rows unchanged when
/// they have no probe).
std::vector<double> drift_corrected_ratios(const std::vector<WallModelRow>& rows);

/// The sweep's genome number `index` drawn from `seed` (also the rows that
/// the model's rates are fitted to, bench/tools/model_rows.cpp).
std::uint64_t wall_model_genome(std::uint64_t seed, int index);

/// Random genomes (wall_model_genome of options.seed) on every mission of `costs`
/// (name, cost model): one row per genome and mission.
std::vector<WallModelRow> wall_model_sweep(
    const std::vector<std::pair<std::string, std::shared_ptr<const CostModel>>>& costs,
    const WallModelOptions& options);

}  // namespace evoprog
