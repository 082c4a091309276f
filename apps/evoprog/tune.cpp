// `evoprog tune`: irace over the genome at EP's number of planner runs, and
// `evoprog tune-run`, the target runner irace calls (docs/peers-ompl-irace.md).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/tuning/irace.hpp"

namespace ev = evoprog;

namespace evoprog::cli {
namespace {

struct TuneArgs {
  std::vector<std::string> scenarios;
  long runs = 0;
  std::string ep_checkpoint, like, output, work_dir, rscript = "Rscript";
  std::uint64_t seed = 1;
  int parallel = 1, final_repeats = 0;
  bool quiet = false;
};

struct TuneRunArgs {
  double expected_time = ProgrammerOptions{}.expected_time_s, w1 = 0.9, w2 = 0.1, max_seconds = 0;
  long max_evaluations = ProgrammerOptions{}.planner_limit.max_evaluations;
  std::string time = "model";
  std::uint64_t seed = 0;
  std::string instance;
  std::vector<std::string> config;
};

int cmd_tune(const TuneArgs& a, const std::string& self) {
  TuneOptions o;
  o.scenarios = a.scenarios;
  o.seed = a.seed;
  o.cli = self;
  o.rscript = a.rscript;
  o.parallel = a.parallel;
  o.quiet = a.quiet;
  int missions = static_cast<int>(a.scenarios.size());
  if (!a.like.empty()) {
    // EP's settings: E_t, W1, W2, the time mode, the run limit, the on-board planner, the final re-scoring.
    const PlannerFile ep = load_planner_file(a.like);
    o.ep = ep.options;
    o.ep.onboard = ep.onboard;
    missions = ep.missions;
  }
  if (!a.ep_checkpoint.empty()) o.max_experiments = ep_planner_runs(a.ep_checkpoint, o.ep, missions);
  if (a.runs > 0) o.max_experiments = a.runs;
  if (a.final_repeats > 0) o.ep.final_repeats = a.final_repeats;
  if (o.max_experiments <= 0) throw ConfigError("tune: give --runs N or --ep-checkpoint FILE");
  o.work_dir = !a.work_dir.empty() ? a.work_dir : a.output + ".irace";
  check_output_folder(a.output, "--output");
  std::string why;
  if (!irace_available(o.rscript, &why)) {
    fmt::print(stderr, "evoprog tune: skipped: {}\n", why);
    return 3;
  }
  if (!a.quiet)
    fmt::print("irace over the genome: {} scenario(s), {} planner runs, seed {}; irace's files in {}\n",
               o.scenarios.size(), o.max_experiments, o.seed, o.work_dir);
  const TuneResult r = tune_with_irace(o);
  save_planner_file(r.file, a.output);
  if (!a.quiet) {
    fmt::print("best genome  {}  ({})\n", genome_to_hex(r.genome), genome_to_string(r.genome));
    fmt::print("irace        {} planner runs; the best's mean cost {:.4f} (F_EP {:.4f}) over {} runs\n", r.experiments,
               r.mean_cost, r.file.evolution.f_ep, r.elite_runs);
    const GenomeScore& s = r.file.rescored;
    fmt::print("rescored     F_EP {:.4f}  F {:.4f}  success {:.2f}  time {:.3g} s  ({} runs on fresh seeds)\n", s.f_ep,
               s.raw_fitness, s.success, s.time_s, s.runs);
    fmt::print("wrote        {}\n", a.output);
  }
  return 0;
}

int cmd_tune_run(const TuneRunArgs& a) {
  ProgrammerOptions opt;
  opt.expected_time_s = a.expected_time;
  opt.w1 = a.w1;
  opt.w2 = a.w2;
  opt.time = parse_time_mode(a.time, "--time");
  opt.planner_limit.max_evaluations = a.max_evaluations;
  opt.planner_limit.max_seconds = a.max_seconds;
  if (!(opt.expected_time_s > 0)) throw ConfigError(fmt::format("--expected-time {}: must be > 0", a.expected_time));
  const std::uint64_t genome = genome_from_irace(a.config);
  fmt::print("{:.17g}\n", irace_run_cost(genome, a.instance, a.seed, opt));
  return 0;
}

}  // namespace

void add_tune(CLI::App& app) {
  auto ta = std::make_shared<TuneArgs>();
  auto* tune = app.add_subcommand("tune", "Configure the genome with irace at EP's number of planner runs");
  tune->add_option("scenario", ta->scenarios, "Scenario files (format 1): irace's instances")
      ->required()
      ->check(CLI::ExistingFile);
  auto* runs = tune->add_option("--runs", ta->runs, "Planner runs irace may use (its maxExperiments)");
  tune->add_option("--ep-checkpoint", ta->ep_checkpoint,
                   "Take the planner runs from EP's checkpoint (evolve --checkpoint): its runs and final re-scoring")
      ->check(CLI::ExistingFile)
      ->excludes(runs);
  tune->add_option("--like", ta->like, "EP's planner file: run limit, clock, E_t, W1, W2 and re-scoring as EP's")
      ->check(CLI::ExistingFile);
  tune->add_option("--seed", ta->seed, "irace's seed")->capture_default_str();
  tune->add_option("-o,--output", ta->output, "Write the planner file (planner.json) here")->required();
  tune->add_option("--work-dir", ta->work_dir, "irace's files and log (default: OUTPUT.irace)");
  tune->add_option("--final-repeats", ta->final_repeats,
                   "Fresh seeds per mission for the planner file's re-scoring (default: EP's)");
  tune->add_option("--parallel", ta->parallel, "Target runs irace runs at once")->capture_default_str();
  tune->add_option("--rscript", ta->rscript, "The Rscript executable")->capture_default_str();
  tune->add_flag("-q,--quiet", ta->quiet, "Print nothing on success");
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  tune->callback([ta, self] { guarded([&] { return cmd_tune(*ta, self); }); });

  auto ra = std::make_shared<TuneRunArgs>();
  auto* run = app.add_subcommand("tune-run", "irace's target runner: one run of a configuration, its EP cost");
  run->add_option("--expected-time", ra->expected_time, "E_t in seconds")->capture_default_str();
  run->add_option("--w1", ra->w1, "W1 of eq. F_EP")->capture_default_str();
  run->add_option("--w2", ra->w2, "W2 of eq. F_EP")->capture_default_str();
  run->add_option("--time", ra->time, "model or measured")->capture_default_str();
  run->add_option("--max-evaluations", ra->max_evaluations, "The run limit's evaluations")->capture_default_str();
  run->add_option("--max-seconds", ra->max_seconds, "The run limit's time (0: 5 E_t)")->capture_default_str();
  run->add_option("seed", ra->seed, "irace's seed of the run")->required();
  run->add_option("instance", ra->instance, "Scenario file")->required()->check(CLI::ExistingFile);
  run->add_option("config", ra->config, "NAME=VALUE of each active parameter");
  run->callback([ra] { guarded([&] { return cmd_tune_run(*ra); }); });
}

}  // namespace evoprog::cli
