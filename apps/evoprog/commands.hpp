#pragma once
// The evoprog commands, shared between main.cpp (parsing) and the command files.
#include <CLI/CLI.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evoprog/programmer/cluster.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/scenario/scenario.hpp"

namespace evoprog::cli {

/// Set by the first SIGINT/SIGTERM while an InterruptGuard lives (interrupt.cpp).
extern std::atomic<bool> g_cancel;

/// Routes SIGINT and SIGTERM to g_cancel while alive (a second signal ends
/// the process at once); the previous handlers come back afterwards.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// The signal received (0: none).
  int signal() const;
  const char* signal_name() const;

 private:
  struct Saved;
  std::unique_ptr<Saved> saved_;
};

/// Runs a command from its parse callback: its evoprog errors leave as CLI11's
/// RuntimeError with main's exit codes (1 input, 2 configuration), and so
/// does a non-zero code it returns.
void guarded(const std::function<int()>& body);
/// "evaluations xE (their fixed part xC), operators xO of the reference".
std::string rates_text(const ModelRates& r);
/// Refuses to start a run whose output would land in a folder that does not exist.
void check_output_folder(const std::string& path, const char* flag);
/// Creates the folder DIR given to FLAG (and its parents); an InputError naming both when it cannot.
void make_output_folder(const std::string& dir, const char* flag);
/// Refuses an image output that is neither .svg nor .png.
void check_image_extension(const std::string& path, const char* flag, const char* what);
/// "60s", "5m", "500ms", "1h", or a plain number of seconds; throws ConfigError naming `flag`.
double parse_duration(const std::string& text, const char* flag);
/// `evoprog bench` (apps/evoprog/bench.cpp): its app, one subcommand per suite,
/// and what runs the chosen suite after parsing.
struct BenchCommand {
  CLI::App* app = nullptr;
  std::vector<CLI::App*> suites;
  std::function<int()> run;
  bool chosen() const {
    for (auto* s : suites)
      if (*s) return true;
    return false;
  }
};
BenchCommand add_bench(CLI::App& app);
/// Refuses a 3-D view output that is not .html.
void check_view_extension(const std::string& path, const char* flag);
/// "NAME (W x H, n radars, ...)".
std::string describe(const Scenario& s);
/// "60s", "5m", "500ms", "20ms", "1h", or a plain number of seconds; ConfigError naming `flag` otherwise.
double parse_duration(const std::string& text, const char* flag);

/// The flags of `evolve` and `adapt`.
struct EvolveArgs {
  std::vector<std::string> scenarios;
  std::vector<std::string> presets;
  std::string preset_seeds;
  int missions = 1;
  std::string budget = "0", expected_time = "10ms";
  bool budget_given = false;       ///< --budget was on the command line
  std::optional<int> generations;  ///< default: 30, or until the budget when --budget is given
  int threads = 0, cluster = 20, repeats = 2;
  int final_repeats = ProgrammerOptions{}.final_repeats, final_candidates = ProgrammerOptions{}.final_candidates;
  int final_race = ProgrammerOptions{}.final_race, final_race_repeats = ProgrammerOptions{}.final_race_repeats;
  int resample_top = ProgrammerOptions{}.resample_top, resample_rounds = ProgrammerOptions{}.resample_rounds;
  std::uint64_t seed = 1;
  double w1 = 0.9, w2 = 0.1;
  std::string time = "model", onboard = "ga";
  std::vector<std::string> fix;  ///< --fix FIELD=N: genome fields held in every genome
  std::string output, log, plot, map, checkpoint;
  std::string view;  ///< --view FILE.html (docs/view.md)
  int checkpoint_every = 1;
  bool resume = false, quiet = false;
  bool calibrate = false;   ///< --calibrate: measure this machine's model rates at start
  std::string model_rates;  ///< --model-rates FILE: the rates `evoprog calibrate` measured (on another machine)
};

/// Adds the evolution flags to `evolve` or `adapt` (adapt: one optional
/// scenario, --budget 60s by default).
void add_evolution_flags(CLI::App& sub, EvolveArgs& a, bool adapt);
/// Runs `evolve` (adapt = false) or `adapt`.
int cmd_evolve(const EvolveArgs& a, const ClusterContext& ctx, bool adapt);

/// Adds `spso` (the SPSO benchmark suite, apps/evoprog/bench_spso.cpp) to the `bench` command.
void add_bench_spso(CLI::App& bench);
/// Adds `tune` (irace over the genome) and `tune-run` (its target runner), which run from their callbacks.
void add_tune(CLI::App& app);
/// Adds `bench latency` to the `bench` command (bench_latency.cpp); it runs from its callback.
void add_bench_latency(CLI::App& bench);
/// Adds `calibrate` (evolve.cpp: this machine's rates of model time into a
/// rates file, for `evolve --model-rates`); it runs from its callback.
void add_calibrate(CLI::App& app);

}  // namespace evoprog::cli
