// `evoprog bench spso`: the SPSO benchmark suite (src/bench/spso.cpp, docs/spso.md).
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "evoprog/bench/spso.hpp"
#include "evoprog/core/error.hpp"

namespace evoprog::cli {

void add_bench_spso(CLI::App& bench) {
  struct Args {
    SpsoBenchOptions o;
    std::string scenario;  // "": scenario 1 in the data folder
    bool quick = false, no_pagmo = false, no_evolve = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* sub = bench.add_subcommand(
      "spso", "SPSO scenario 1 (Phung & Ha 2021): named planners, EP's evolved planner and the pagmo2 peers");
  sub->add_option("--scenario", a->scenario,
                  "The SPSO scenario file (default: spso/scenario-1.json in the data folder, $EVOPROG_DATA or the "
                  "repository's data/)");
  sub->add_option("--runs", a->o.runs, "Seeds per planner")->capture_default_str();
  sub->add_option("--seed", a->o.seed, "First seed")->capture_default_str();
  sub->add_option("--budget", a->o.evolve_budget_s, "Wall-time budget of EP's evolution, seconds")
      ->capture_default_str();
  sub->add_option("--evaluations", a->o.evaluations, "Evaluations per run")->capture_default_str();
  sub->add_option("--expected-time", a->o.expected_time_s, "E_t of EP's evolution, seconds")->capture_default_str();
  sub->add_option("--threads", a->o.threads, "Worker threads (runs in parallel distort their times)")
      ->capture_default_str();
  sub->add_option("-o,--output", a->o.output_dir, "Folder for report.md, runs.csv and best-paths.svg")->required();
  sub->add_flag("--quick", a->quick, "Tiny budgets (2 runs, 2000 evaluations, a 2-generation evolution): a smoke test");
  sub->add_flag("--no-pagmo", a->no_pagmo, "Leave out the pagmo2 peers");
  sub->add_flag("--no-evolve", a->no_evolve, "Leave out EP's evolved planner");
  sub->add_flag("-q,--quiet", a->quiet, "Print only the summary");
  sub->callback([a, sub] {
    try {
      make_output_folder(a->o.output_dir, "--output");
      SpsoBenchOptions o = a->o;
      o.scenario = a->scenario;
      o.pagmo = !a->no_pagmo;
      o.evolve = !a->no_evolve;
      if (a->quick) {
        o.runs = sub->count("--runs") ? o.runs : 2;
        o.evaluations = sub->count("--evaluations") ? o.evaluations : 2000;
        o.evolve_generations = 2;
        o.evolve_cluster = 6;
        o.evolve_budget_s = sub->count("--budget") ? o.evolve_budget_s : 5;
      }
      o.command = fmt::format(
          "evoprog bench spso{} --runs {} --seed {} --evaluations {} --budget {} "
          "--expected-time {} --threads {} --output {}{}{}{}",
          o.scenario.empty() ? "" : " --scenario " + o.scenario, o.runs, o.seed, o.evaluations, o.evolve_budget_s,
          o.expected_time_s, o.threads, o.output_dir, a->quick ? " --quick" : "", a->no_pagmo ? " --no-pagmo" : "",
          a->no_evolve ? " --no-evolve" : "");
      const bool quiet = a->quiet;
      const SpsoBenchResult r = run_spso_bench(o, [quiet](const std::string& m) {
        if (!quiet) {
          fmt::print("{}\n", m);
          std::fflush(stdout);
        }
      });
      fmt::print("{:<17} {:>5} {:>8} {:>9} {:>9} {:>7} {:>8}\n", "planner", "runs", "feasible", "best", "mean", "sd",
                 "time s");
      for (const SpsoSummary& s : r.summaries)
        fmt::print("{:<17} {:>5} {:>8} {:>9.2f} {:>9.2f} {:>7.2f} {:>8.3f}\n", s.planner, s.runs, s.feasible, s.best,
                   s.mean, s.sd, s.mean_wall_s);
      fmt::print("wrote {0}/report.md {0}/runs.csv {0}/best-paths.svg\n", o.output_dir);
    } catch (const InputError& e) {
      fmt::print(stderr, "evoprog: error: {}\n", e.what());
      throw CLI::RuntimeError(1);
    } catch (const Error& e) {
      fmt::print(stderr, "evoprog: error: {}\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace evoprog::cli
