#pragma once
// One whole evolution as the CLI's `evolve` and `adapt` run it (issue 9: a
// thin CLI; issue 13: interruptible, checkpoints rotated): the missions, the
// Programmer with its evaluator, checkpoints, the re-scoring of the finalists
// and the planner file. See docs/programmer.md and docs/robustness.md.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/calibration.hpp"
#include "evoprog/planner/path_planner.hpp"
#include "evoprog/programmer/cluster.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/scenario/scenario.hpp"

namespace evoprog {

/// The scenarios of an evolution and their missions.
struct EvolveMissions {
  std::vector<std::shared_ptr<const Scenario>> scenarios;
  std::vector<ScenarioRef> refs;
  std::vector<std::shared_ptr<const CostModel>> costs;  ///< costs[0]: the first scenario's own start and goal
};

/// Scenario files, then presets x seeds ("A-B" or "A"; "" = seed 1), or the
/// built-in default; each scenario gives its own start/goal plus
/// `missions_per_scenario - 1` random pairs drawn from `seed`.
EvolveMissions build_missions(const std::vector<std::string>& files, const std::vector<std::string>& presets,
                              const std::string& preset_seeds, int missions_per_scenario, std::uint64_t seed);

/// What a checkpoint must share with the run that resumes it, beyond what
/// Programmer::load_state checks (seed, cluster, repeats, on-board genome).
nlohmann::json checkpoint_settings(const EvolveMissions& m, const ProgrammerOptions& o);
/// The previous good checkpoint kept beside `path` ("PATH.1").
std::string previous_checkpoint(const std::string& path);
/// Writes the state: the checkpoint at `path` (if any) becomes PATH.1 first,
/// then `path` is written atomically, so a good checkpoint always exists.
void write_checkpoint(const Programmer& prog, const std::string& path, const nlohmann::json& settings);
/// Loads the checkpoint at `path` into `prog`; when it is missing, truncated
/// or corrupted, falls back to PATH.1 and says why in `note` (a checkpoint of
/// other settings is a ConfigError, never a fallback). Returns the file used.
std::string resume_checkpoint(Programmer& prog, const std::string& path, const nlohmann::json& settings,
                              std::string& note);

/// Sees an evolution: each generation, each phase's progress, and may cancel.
class EvolveObserver {
 public:
  virtual ~EvolveObserver() = default;
  /// The run resumed from `file` at `generation`; `note` says why a fallback was taken ("" otherwise).
  virtual void resumed(const std::string& file, int generation, const std::string& note) {
    (void)file, (void)generation, (void)note;
  }
  /// One complete generation.
  virtual void generation(const GenerationRecord& r) { (void)r; }
  /// Progress of a phase other than the generations ("rescoring"): `done` of `total` after `elapsed_s`.
  virtual void phase(const std::string& name, int done, int total, double elapsed_s) {
    (void)name, (void)done, (void)total, (void)elapsed_s;
  }
};

/// One evolution to run.
struct EvolveRequest {
  EvolveMissions missions;
  ProgrammerOptions options;
  int threads = 0;  ///< per process (0 = all cores)
  ClusterContext cluster;
  std::string checkpoint;  ///< "" = none
  int checkpoint_every = 1;
  bool resume = false;
  std::string onboard_name;                   ///< the on-board planner's registry name ("" = a genome)
  bool rescore_onboard = false;               ///< adapt: also re-score the on-board genome on fresh seeds
  const std::atomic<bool>* cancel = nullptr;  ///< set (e.g. by a signal handler) to interrupt the run
  /// evolve --calibrate: the calibration that options.model_rates come from,
  /// and how to measure it again (calibrate() on the same missions). Once the
  /// generations end, evolve() measures it again; when the same calibration
  /// runs now take less than kRecalibrationFaster of their first wall time
  /// (the machine was slow when the first was taken, as a shared machine is
  /// for minutes at a time), the re-scoring, the race and the planner file
  /// take the second calibration's rates (faster_machine(),
  /// planner/calibration.hpp; docs/speed.md "A second calibration"). One
  /// process only, as --calibrate.
  std::optional<Calibration> calibration;
  std::function<Calibration()> recalibrate;
};

/// What an evolution gives.
struct Evolved {
  bool has_result = false;       ///< false when interrupted before the first generation was scored
  bool interrupted = false;      ///< the cancel flag ended it; `planner` is the best of the last complete generation
  PlannerFile planner;           ///< the planner file (genome, scores, seeds, options)
  GenomeScore onboard_rescored;  ///< the on-board genome on fresh seeds (rescore_onboard)
  std::vector<GenerationRecord> log;
  long evaluations = 0;
  std::string resumed_from;  ///< the checkpoint file the run resumed from ("" = a fresh run)
  /// The second calibration (EvolveRequest::recalibrate), when one was taken,
  /// and whether its rates replaced the first's.
  std::optional<Calibration> recalibration;
  bool recalibrated = false;
};

/// The on-board planner of an evolution from its text: a genome (hex "0x..."
/// or 64 binary digits, name "") or a registry name whose spec the genome
/// expresses (ConfigError otherwise, naming `flag`).
struct Onboard {
  std::uint64_t genome = 0;
  std::string name;  ///< the registry name ("" for a genome)
};
Onboard resolve_onboard(const std::string& text, const std::string& flag = "--onboard");

/// One run of `genome` on `cost` as the evolution runs it: its run limit and
/// clock (run_limit, run_clock), its model rates, and a seed derived from the
/// evolution's seed and the genome (the maps and the adapt table of the CLI).
/// `time_s` is the run's time under the evolution's time mode.
struct EvolutionRun {
  PlanOutcome outcome;
  double time_s = 0;
  std::uint64_t seed = 0;
};
EvolutionRun run_as_evolved(std::uint64_t genome, const std::shared_ptr<const CostModel>& cost,
                            const ProgrammerOptions& options);

/// Runs the evolution: resume, generations (checkpoints every
/// `checkpoint_every` and at the end or interruption, on rank 0), the
/// re-scoring of the finalists (with progress), the planner file. Every rank
/// of a cluster calls it; the planner file is complete on rank 0.
Evolved evolve(const EvolveRequest& req, EvolveObserver& observer);

}  // namespace evoprog
