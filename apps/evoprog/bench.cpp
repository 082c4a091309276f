// evoprog bench SUITE: the paper's experiments at equal budgets (docs/bench.md).
// Parsing and the progress line only; the suites live in the library
// (include/evoprog/bench/suite.hpp).
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "evoprog/bench/suite.hpp"
#include "evoprog/core/error.hpp"

namespace evoprog::cli {

namespace {

struct BenchArgs {
  int runs = 100, anytime_runs = 0, threads = 0, evolve_missions = 1;
  std::string budget = "60s", output = "bench-results", data;
  std::uint64_t seed = 1;
  std::vector<std::string> planners;
  bool quick = false, quiet = false, view = false, resume = false;
};

std::string minutes(double s) {
  if (s < 0) return "?";
  if (s < 90) return fmt::format("{:.0f} s", s);
  return fmt::format("{:.1f} min", s / 60);
}

int run_bench(const std::string& suite, const BenchArgs& a, const std::string& command) {
  bench::SuiteOptions o;
  if (a.quick) o = bench::quick_options(o);
  if (!a.quick || a.runs != 100) o.runs = a.runs;
  if (a.anytime_runs > 0) o.anytime_runs = a.anytime_runs;
  if (!a.quick || a.budget != "60s") o.evolve_budget_s = parse_duration(a.budget, "--budget");
  o.threads = a.threads;
  o.seed = a.seed;
  o.output_dir = a.output;
  o.data_dir = a.data;
  o.planners = a.planners;
  o.command = command;
  o.view = a.view;
  o.evolve_missions = a.evolve_missions;
  o.resume = a.resume;
  const bool tty = isatty(fileno(stderr)) != 0;
  std::size_t width = 0;
  if (!a.quiet)
    o.progress = [&](const bench::Progress& p) {
      const std::string line =
          fmt::format("[{}] {}: {} {}/{}{}  elapsed {}  left {}", p.suite, p.scenario, p.phase, p.done, p.total,
                      p.phase.rfind("evolve", 0) == 0 ? " s" : " runs", minutes(p.elapsed_s), minutes(p.left_s));
      if (tty) {
        fmt::print(stderr, "\r{}{}", line, std::string(line.size() < width ? width - line.size() : 0, ' '));
        width = line.size();
      } else {
        fmt::print(stderr, "{}\n", line);
      }
      std::fflush(stderr);
    };
  make_output_folder(a.output, "--output");
  // Ctrl-C or SIGTERM: the runs under way finish, the completed ones are written (runs.csv).
  InterruptGuard guard;
  o.cancel = &g_cancel;
  std::vector<bench::SuiteResult> results;
  try {
    results = bench::run_suites(suite, o);
  } catch (const bench::Interrupted& e) {
    if (tty && width > 0) fmt::print(stderr, "\n");
    fmt::print(stderr, "evoprog: {} by {}{}; --resume continues it\n", e.what(), guard.signal_name(),
               suite == "all" ? "; the suites before it are whole" : "");
    return 128 + guard.signal();
  }
  if (tty && width > 0) fmt::print(stderr, "\n");
  for (const auto& r : results)
    fmt::print("{}: {} runs; wrote {}/report.md, runs.csv and {} more files\n", r.suite, r.runs.size(), r.folder,
               r.files.size() - 2);
  return 0;
}

}  // namespace

BenchCommand add_bench(CLI::App& app) {
  auto* bench = app.add_subcommand(
      "bench", "Run the paper's experiments at equal budgets and write their reports (docs/bench.md)");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  static const char* const about[] = {
      "Obstacle density: the four density maps of the paper",
      "Topographic relief: the paper's four terrains",
      "Missions: 100 random start/goal pairs on each density map, planners evolved once per map",
      "Comparison: every planner on Cases 1-4 and the paper's two random maps",
      "Every suite above",
  };
  BenchCommand cmd;
  cmd.app = bench;
  for (std::size_t i = 0; i < bench::suite_names().size(); ++i) {
    const std::string name = bench::suite_names()[i];
    auto* sub = bench->add_subcommand(name, about[i]);
    BenchArgs& a = *args;
    sub->add_option("--runs", a.runs, "Runs per planner, map and budget (missions per map in `missions`)")
        ->capture_default_str();
    // The missions suite has no anytime curves: it does not take their option.
    const bool maps_suite = name != "missions";
    if (maps_suite)
      sub->add_option("--anytime-runs", a.anytime_runs,
                      "Runs per planner and limit of the anytime curves (0: = --runs)")
          ->capture_default_str();
    sub->add_option("--budget", a.budget, "EP's evolution time per map and budget mode (60s, 5m, ...)")
        ->capture_default_str();
    sub->add_option("--seed", a.seed, "Master seed; every run's seed derives from it")->capture_default_str();
    sub->add_option("--threads", a.threads, "Threads (0 = all cores)")->capture_default_str();
    sub->add_option("-o,--output", a.output, "Folder of the reports (one sub-folder per suite)")->capture_default_str();
    sub->add_option("--planner", a.planners,
                    "Compare only these planners: registry names or planner files (FILE.json, e.g. evoprog "
                    "tune's), a row named by the file's stem (may be repeated; EP is always in)");
    sub->add_option("--data", a.data,
                    "The folder that holds paper/ (default: $EVOPROG_DATA or the repository's data/)");
    sub->add_flag("--quick", a.quick,
                  "Small sizes (4 runs, 3 anytime runs, 6 s of evolution): a few minutes on 2 cores");
    sub->add_flag("--view", a.view,
                  maps_suite ? "Also write a 3-D view (view-MAP.html) of each map's paths beside its map"
                             : "Also write a 3-D view (view-MAP.html) of each map's paths on its first mission");
    sub->add_flag("-q,--quiet", a.quiet, "No progress line");
    sub->add_flag("--resume", a.resume,
                  "Continue an interrupted run in the same --output: keep its runs.csv and evolved planners, run "
                  "what is missing (same --seed and --budget)");
    if (name == "missions" || name == "all")
      sub->add_option("--evolve-missions", a.evolve_missions,
                      "missions suite: EP evolves each map's planner on its own mission and K-1 random ones (seeds "
                      "apart from the flown missions)")
          ->capture_default_str();
    cmd.suites.push_back(sub);
  }
  cmd.run = [args, suites = cmd.suites]() {
    for (auto* sub : suites) {
      if (!*sub) continue;
      std::string command = "evoprog bench " + sub->get_name();
      for (const auto* o : sub->get_options())
        if (o->count() > 0 && o->get_name() != "--help") {
          command += " " + o->get_name();
          if (o->get_expected_max() != 0)
            for (const auto& v : o->results()) command += " " + v;
        }
      return run_bench(sub->get_name(), *args, command);
    }
    return 2;
  };
  return cmd;
}

}  // namespace evoprog::cli
