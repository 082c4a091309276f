// `evoprog bench latency`: a planner's wall-time percentiles, model time and
// success rate over N seeds on one scenario (include/evoprog/bench/latency.hpp;
// docs/speed.md).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "commands.hpp"
#include "evoprog/bench/latency.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog::cli {

namespace {

struct LatencyArgs {
  std::string scenario, preset, planner = "ga", genome, planner_file, deadline;
  std::uint64_t preset_seed = 1, seed = 1;
  int runs = 100;
  int warmup = 1;
};

int cmd_bench_latency(const LatencyArgs& a) {
  if (a.runs < 1) throw ConfigError(fmt::format("--runs {}: give at least 1 run", a.runs));
  if (a.warmup < 0) throw ConfigError(fmt::format("--warmup {}: must be 0 or more", a.warmup));
  std::shared_ptr<const Scenario> scenario;
  if (!a.preset.empty())
    scenario = std::make_shared<const Scenario>(generate_preset(a.preset, a.preset_seed));
  else if (!a.scenario.empty())
    scenario = std::make_shared<const Scenario>(load_scenario(a.scenario));
  else
    scenario = std::make_shared<const Scenario>(default_scenario());
  PlannerChoice choice;
  if (!a.planner_file.empty())
    choice.planner_file = a.planner_file;
  else if (!a.genome.empty())
    choice.genome = parse_genome(a.genome);
  else
    choice.name = a.planner;
  const ResolvedPlanner planner = resolve_planner(choice);
  LatencyOptions opt;
  opt.runs = a.runs;
  opt.first_seed = a.seed;
  opt.warmup = a.warmup;
  if (!a.deadline.empty()) opt.budget.deadline_s = parse_duration(a.deadline, "--deadline");
  const auto cost = make_cost_model(std::make_shared<const Mission>(scenario));
  const LatencyReport r = measure_latency(planner, cost, opt);
  fmt::print("scenario   {}\n", describe(*scenario));
  fmt::print("planner    {}{}\n", planner.name,
             planner.genome.empty() ? "" : "  genome " + genome_to_hex(parse_genome(planner.genome)));
  fmt::print("runs       {} (seeds {}..{}, after {} untimed){}\n", r.runs, a.seed,
             a.seed + static_cast<std::uint64_t>(r.runs) - 1, opt.warmup,
             opt.budget.deadline_s > 0 ? fmt::format(", deadline {:g} ms ({} runs stopped there)",
                                                     opt.budget.deadline_s * 1e3, r.deadline_stops)
                                       : "");
  fmt::print("wall       p50 {:.3f} ms  p90 {:.3f} ms  p99 {:.3f} ms  max {:.3f} ms\n", r.wall_p50_s * 1e3,
             r.wall_p90_s * 1e3, r.wall_p99_s * 1e3, r.wall_max_s * 1e3);
  fmt::print("model      p50 {:.3f} ms  p90 {:.3f} ms  p99 {:.3f} ms  max {:.3f} ms\n", r.model_p50_s * 1e3,
             r.model_p90_s * 1e3, r.model_p99_s * 1e3, r.model_max_s * 1e3);
  fmt::print("cpu        p50 {:.3f} ms  p99 {:.3f} ms  (the planning thread)\n", r.cpu_p50_s * 1e3, r.cpu_p99_s * 1e3);
  fmt::print("wall/model {:.2f} (medians)\n", r.model_p50_s > 0 ? r.wall_p50_s / r.model_p50_s : 0.0);
  fmt::print("success    {:.1f} %  ({:.0f} evaluations per run)\n", r.success_rate * 100, r.mean_evaluations);
  fmt::print("strict     {:.1f} %  (and no segment across a no-fly zone)\n", r.strict_success_rate * 100);
  fmt::print("fitness    mean {:.4f}  median {:.4f}  (F of the paths; of the successes: {})\n", r.fitness_mean,
             r.fitness_median, r.runs > r.failures ? fmt::format("mean {:.4f}", r.success_fitness_mean) : "none");
  if (r.failures > 0) {
    const auto& f = r.failed_by;
    fmt::print("failed     {} runs, violating climb {}, glide {}, min_height {}, no_fly {}, range {}\n", r.failures,
               f[0], f[1], f[2], f[3], f[4]);
  }
  return 0;
}

}  // namespace

void add_bench_latency(CLI::App& bench) {
  auto args = std::make_shared<LatencyArgs>();
  auto* sub = bench.add_subcommand(
      "latency", "Run one planner N times on a scenario: wall-time p50/p90/p99/max, model time, success rate");
  sub->add_option("scenario", args->scenario, "Scenario file (the built-in default without)")->check(CLI::ExistingFile);
  sub->add_option("--preset", args->preset, "Generate the scenario from a preset instead (evoprog scenario --list)");
  sub->add_option("--preset-seed", args->preset_seed, "Seed of the preset generator")->capture_default_str();
  auto* opt_planner =
      sub->add_option("--planner", args->planner, "Named planner (see `evoprog planners`)")->capture_default_str();
  auto* opt_genome = sub->add_option("--genome", args->genome, "64-bit planner genome");
  auto* opt_pfile =
      sub->add_option("--planner-file", args->planner_file, "Evolved planner file")->check(CLI::ExistingFile);
  opt_planner->excludes(opt_genome);
  opt_pfile->excludes(opt_planner)->excludes(opt_genome);
  sub->add_option("--runs", args->runs, "Number of runs")->capture_default_str();
  sub->add_option("--warmup", args->warmup, "Untimed runs first (seeds before --seed): a replanning program is warm")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "User seed of the first run (then +1 per run)")->capture_default_str();
  sub->add_option("--deadline", args->deadline, "Hard wall-clock deadline of every run (e.g. 20ms)");
  // The command runs from its parse callback (main.cpp only creates `bench`).
  sub->callback([args] { guarded([&] { return cmd_bench_latency(*args); }); });
}

}  // namespace evoprog::cli
