#pragma once
// irace (López-Ibáñez et al. 2016, "The irace package: Iterated racing for
// automatic algorithm configuration") over the 64-bit genome: the peer of
// EP's own search at the same number of planner runs (docs/peers-ompl-irace.md).
// irace runs in R (Rscript); evoprog writes its parameter, scenario and target
// runner files, runs it, and turns the best configuration into a planner file.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "evoprog/programmer/programmer.hpp"
#include "evoprog/report/planner_file.hpp"

namespace evoprog {

/// irace's parameter file for the genome: one categorical parameter per field
/// (End_param split by End), with the conditions of docs/peers-ompl-irace.md.
std::string irace_parameter_file();

/// The genome of an irace configuration: "NAME=VALUE" arguments as the target
/// runner receives them (a field irace left inactive is 0). Throws ConfigError
/// for an unknown name or a value out of the field's range.
std::uint64_t genome_from_irace(const std::vector<std::string>& args);
/// The configuration of a genome, as irace's configurations file lists it
/// (header line and value line; inactive fields are NA).
std::string irace_configuration(std::uint64_t genome);

/// The cost of one run as EP scores it (eq. `F_EP`, docs/programmer.md):
/// W1·F' + W2·F_t/E_t of the single run, F' = F + 10·violation + the failure
/// penalty; the mean over runs of this cost is 1/F_EP. The run is EP's
/// run_genome on the scenario's own mission (mission 0, repetition 0, seed base `seed`).
double irace_run_cost(std::uint64_t genome, const std::string& scenario_file, std::uint64_t seed,
                      const ProgrammerOptions& opt);

/// EP's planner runs in an evolution, from its checkpoint (`evolve --checkpoint`):
/// every run of every genome scored (the cache, resampling included), plus the
/// final re-scoring of min(final_candidates, genomes) on final_repeats seeds per mission.
long ep_planner_runs(const std::string& checkpoint_file, const ProgrammerOptions& opt, int missions);

/// Is Rscript with the irace package there? `why` says what is missing.
bool irace_available(const std::string& rscript, std::string* why);

/// One tuning.
struct TuneOptions {
  std::vector<std::string> scenarios;  ///< scenario files: irace's instances (each with its own mission)
  long max_experiments = 0;            ///< irace's maxExperiments: planner runs
  std::uint64_t seed = 1;
  ProgrammerOptions ep;  ///< E_t, W1, W2, time mode, run limit, final_repeats: as EP's
  std::string cli;       ///< the evoprog executable the target runner calls
  std::string work_dir;  ///< irace's files and log go here (created)
  std::string rscript = "Rscript";
  int parallel = 1;  ///< irace's parallel runs
  bool quiet = false;
};

/// What a tuning found.
struct TuneResult {
  std::uint64_t genome = 0;
  long experiments = 0;  ///< planner runs irace used
  double mean_cost = 0;  ///< irace's mean cost of the best configuration (1/F_EP)
  int elite_runs = 0;    ///< runs behind that mean
  PlannerFile file;      ///< the planner file (re-scored on fresh seeds as EP's)
};

/// Runs irace and returns the best configuration as a planner file (not saved).
/// Throws ConfigError when R or irace is missing, InputError when irace fails.
TuneResult tune_with_irace(const TuneOptions& o);

}  // namespace evoprog
