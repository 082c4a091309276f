#pragma once
// The SPSO benchmark suite (issue 11; Phung & Ha 2021,
// ../shared/spec/spso-benchmark.md): the named planners, EP's planner evolved
// on SPSO scenario 1 and the pagmo2 peers, each over many seeds at SPSO's
// budget, with a report beside the reference figures. Used by `evoprog bench
// spso` and the Python bindings. See docs/spso.md.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evoprog/report/plan_io.hpp"

namespace evoprog {

/// The settings of one SPSO bench.
struct SpsoBenchOptions {
  std::string scenario;  ///< the scenario file ("": spso/scenario-1.json in bench::default_data_dir())
  /// Named planners (registry names); every registered pagmo-* peer is added when `pagmo` is set.
  std::vector<std::string> planners{"ga", "cipso", "jade", "cipde", "mwps", "hsgwo", "hhpso"};
  bool pagmo = true;
  bool evolve = true;             ///< evolve EP's planner on the scenario and run it ("ep-evolved")
  int runs = 10;                  ///< seeds per planner: seed .. seed + runs - 1
  std::uint64_t seed = 1;         ///< the first run seed; the evolution's master seed derives from it
  long evaluations = 100500;      ///< per run: SPSO's 500 particles x 200 iterations + 500
  double evolve_budget_s = 120;   ///< wall-time budget of EP's evolution
  int evolve_generations = 0;     ///< EP's outer generations (0: until the budget)
  int evolve_cluster = 20;        ///< genomes in EP's cluster
  double expected_time_s = 0.05;  ///< E_t of the evolution (docs/spso.md)
  int threads = 1;                ///< worker threads for the runs and the evolution
  std::string output_dir;         ///< report.md, runs.csv, best-paths.svg go here ("" = none)
  std::string command;            ///< the command line, written into the report
};

/// One run of one planner.
struct SpsoRun {
  std::string planner;
  PlanResult result;
};

/// The figures of one planner over its runs.
struct SpsoSummary {
  std::string planner;
  int runs = 0, feasible = 0;
  double best = 0, mean = 0, sd = 0;  ///< of the SPSO cost of the returned paths
  double mean_wall_s = 0;
  double mean_evaluations = 0;
};

/// Everything one bench produced.
struct SpsoBenchResult {
  std::vector<SpsoRun> runs;
  std::vector<SpsoSummary> summaries;  ///< one per planner, in run order
  std::string evolved_genome;          ///< EP's evolved genome (hex), "" without evolution
  double evolve_wall_s = 0;
  int evolve_generations = 0;
  std::vector<std::string> pagmo_built;  ///< the pagmo-* peers of this build
};

/// Runs the bench; `log` (may be empty) gets one line per finished step.
SpsoBenchResult run_spso_bench(const SpsoBenchOptions& opt, const std::function<void(const std::string&)>& log = {});

/// Best / mean / sd of the cost of one planner's runs.
SpsoSummary summarize(const std::string& planner, const std::vector<const PlanResult*>& runs);

}  // namespace evoprog
