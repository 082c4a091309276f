#pragma once
// The paper's four experiment groups (section V, ../shared/spec/experiments.md)
// as benchmark suites at equal budgets (docs/bench.md): which scenarios, which
// planners, which budgets, every run recorded, and one report per suite.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evoprog/core/error.hpp"
#include "evoprog/evaluation/evaluation.hpp"

namespace evoprog::bench {

/// The suite names `evoprog bench` takes, `all` last.
const std::vector<std::string>& suite_names();

/// What a progress callback sees: the phase and how far it is.
struct Progress {
  std::string suite, scenario, phase;  ///< phase: "evolve", "evolve (uniform)", "runs"
  long done = 0, total = 0;            ///< runs (or seconds of evolution) done / planned in this phase
  double elapsed_s = 0;                ///< since the suite started
  double left_s = -1;                  ///< an estimate of the time left in the suite (-1: unknown)
};

/// The settings of one `evoprog bench` invocation.
struct SuiteOptions {
  int runs = 100;                     ///< runs per planner, scenario and budget (missions per map in `missions`)
  int anytime_runs = 0;               ///< runs per planner and limit of the anytime curves (0: = runs)
  double evolve_budget_s = 60;        ///< EP's evolution time per scenario and budget mode
  std::uint64_t seed = 1;             ///< master seed: every run's seed derives from it
  int threads = 0;                    ///< 0: all cores
  std::string output_dir;             ///< one folder per suite is made in it
  std::string data_dir;               ///< the folder holding paper/ ("": default_data_dir())
  std::vector<std::string> planners;  ///< registry names or planner files (.json) (empty: every registry planner)
  std::vector<double> anytime_s{0.005, 0.01, 0.02, 0.05, 0.1, 0.2};  ///< the anytime limits
  std::string command;                                               ///< the command line, written into the report
  bool quick = false;                                                ///< marks the report as a quick run
  bool view = false;        ///< also write a 3-D view (view-MAP.html, docs/view.md) beside each map's paths
  int evolve_missions = 1;  ///< missions suite: EP evolves on the map's own mission and K-1 random ones
  /// Called under a lock, at most twice a second; once it throws, never again.
  std::function<void(const Progress&)> progress;
  /// Once set (by a signal handler, another thread, or the suite itself when
  /// `progress` throws), the suite starts no more runs or evolutions: the runs
  /// under way finish, runs.csv is written with every completed run, and
  /// run_suites throws Interrupted (or the callback's exception). nullptr: the
  /// suite watches only its callback.
  std::atomic<bool>* cancel = nullptr;
  /// Continue an interrupted suite in the same output_dir: the runs of its
  /// runs.csv and its evolved planner files are taken as they are (checked to
  /// be of the same seeds and budget), only what is missing runs; the reports
  /// are then written over the whole.
  bool resume = false;
};

/// Thrown by run_suites when SuiteOptions::cancel stopped a suite; its runs.csv
/// holds the runs completed before it stopped (the suites before it are whole).
class Interrupted : public Error {
 public:
  Interrupted(std::string folder, std::size_t runs);
  const std::string& folder() const { return folder_; }
  std::size_t runs() const { return runs_; }

 private:
  std::string folder_;
  std::size_t runs_;
};

/// The folder holding the paper's maps (paper/) when SuiteOptions::data_dir
/// is empty: $EVOPROG_DATA, else the repository's data/.
std::string default_data_dir();

/// The small sizes of `--quick` (a few minutes on 2 cores): 4 runs, 3 anytime
/// runs, 6 s of evolution, applied to `o`'s defaults unless set.
SuiteOptions quick_options(SuiteOptions o);

/// One planner run of a suite: a row of runs.csv.
struct RunRecord {
  std::string suite, scenario, planner;
  std::string mode;    ///< native, uniform, equal-time, anytime
  double limit_s = 0;  ///< the running-time limit of equal-time and anytime runs (0: none)
  int run = 0;         ///< run index (mission index in `missions`)
  std::uint64_t seed = 0;
  double start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  Evaluation eval;
  bool strict_success = false;  ///< eval.success and no segment crosses a no-fly zone
  double wall_s = 0, model_s = 0;
  long evaluations = 0;
  int generations = 0;
  std::string status;
};

/// What a suite leaves behind (also written into its folder).
struct SuiteResult {
  std::string suite, folder;
  std::vector<RunRecord> runs;
  std::vector<std::string> files;  ///< every file written, relative to the folder
};

/// Runs a suite (or every suite for `all`, in the order of suite_names()) and
/// writes report.md, runs.csv, the figures and the evolved planner files into
/// `<output_dir>/<suite>/`. Checks every option before any work: throws
/// ConfigError for an unknown suite or planner or a bad size, InputError for a
/// missing map.
std::vector<SuiteResult> run_suites(const std::string& suite, const SuiteOptions& opt);

/// runs.csv: a header, then one line per run.
std::string runs_csv(const std::vector<RunRecord>& runs);
/// Reads a runs.csv written by runs_csv (figures as written: 9 significant
/// digits, times 6); InputError naming the file, line and field otherwise.
std::vector<RunRecord> read_runs_csv(const std::string& path);

}  // namespace evoprog::bench
