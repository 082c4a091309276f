// `evoprog evolve` and `evoprog adapt`: the Evolutionary Programmer on the
// command line (docs/programmer.md, docs/formats.md). Parse the flags, build
// the missions, run the library's Programmer, print and write the outputs.
#include <fmt/format.h>

#include <atomic>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "evoprog/api/evolve.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/calibration.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/map.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/report/plot.hpp"
#include "evoprog/report/view.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog::cli {

/// "60s", "5m", "500ms", "1h", or a plain number of seconds (commands.hpp).
double parse_duration(const std::string& text, const char* flag) {
  const auto bad = [&](const std::string& why) {
    return ConfigError(fmt::format("{} {}: {} (use e.g. 60s, 5m, 500ms, or a number of seconds)", flag, text, why));
  };
  std::size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(text, &pos);
  } catch (const std::exception&) {
    throw bad("not a duration");
  }
  const std::string unit = text.substr(pos);
  double scale = 0;
  if (unit.empty() || unit == "s")
    scale = 1;
  else if (unit == "ms")
    scale = 1e-3;
  else if (unit == "us")
    scale = 1e-6;
  else if (unit == "m" || unit == "min")
    scale = 60;
  else if (unit == "h")
    scale = 3600;
  else
    throw bad(fmt::format("unknown unit '{}'", unit));
  if (!std::isfinite(v) || v < 0 || std::isspace(static_cast<unsigned char>(text.front())))
    throw bad("not a non-negative duration");
  return v * scale;
}

namespace {

ProgrammerOptions build_options(const EvolveArgs& a) {
  ProgrammerOptions o;
  if (a.cluster < 2) throw ConfigError(fmt::format("--cluster {}: the cluster needs at least 2 genomes", a.cluster));
  if (a.generations && *a.generations < 0)
    throw ConfigError(fmt::format("--generations {}: must be 0 or more", *a.generations));
  if (a.final_race < 0) throw ConfigError(fmt::format("--final-race {}: must be 0 or more", a.final_race));
  if (a.final_race_repeats < 1)
    throw ConfigError(fmt::format("--final-race-repeats {}: at least one run per racer", a.final_race_repeats));
  if (a.repeats < 1) throw ConfigError(fmt::format("--repeats {}: at least one run per genome", a.repeats));
  if (a.final_repeats < 1)
    throw ConfigError(fmt::format("--final-repeats {}: at least one run to re-score the best", a.final_repeats));
  if (a.final_candidates < 1)
    throw ConfigError(
        fmt::format("--final-candidates {}: at least one genome to re-score at the end", a.final_candidates));
  if (a.resample_top < 0) throw ConfigError(fmt::format("--resample-top {}: must be 0 or more", a.resample_top));
  if (a.resample_rounds < 0)
    throw ConfigError(fmt::format("--resample-rounds {}: must be 0 or more", a.resample_rounds));
  if (a.threads < 0) throw ConfigError(fmt::format("--threads {}: must be 0 (all cores) or more", a.threads));
  if (a.missions < 1) throw ConfigError(fmt::format("--missions {}: at least one mission per scenario", a.missions));
  if (a.checkpoint_every < 1)
    throw ConfigError(fmt::format("--checkpoint-every {}: must be 1 or more", a.checkpoint_every));
  if (!std::isfinite(a.w1) || !std::isfinite(a.w2) || a.w1 < 0 || a.w2 < 0 || std::abs(a.w1 + a.w2 - 1) > 1e-9)
    throw ConfigError(
        fmt::format("--w1 {:g} --w2 {:g}: the weights must be non-negative and sum to 1 (they sum to {:g})", a.w1, a.w2,
                    a.w1 + a.w2));
  o.cluster = a.cluster;
  o.budget_s = parse_duration(a.budget, "--budget");
  // A budget given alone is the run's length: the generations go on until it
  // (docs/programmer.md, "Terminate and output").
  o.generations = a.generations ? *a.generations : (a.budget_given && o.budget_s > 0 ? 0 : 30);
  o.expected_time_s = parse_duration(a.expected_time, "--expected-time");
  if (!(o.expected_time_s > 0))
    throw ConfigError(fmt::format("--expected-time {}: E_t must be positive", a.expected_time));
  if (o.generations == 0 && !(o.budget_s > 0))
    throw ConfigError("--generations 0 without --budget: the evolution would never end; give either or both");
  o.w1 = a.w1;
  o.w2 = a.w2;
  o.repeats = a.repeats;
  o.final_repeats = a.final_repeats;
  o.final_candidates = a.final_candidates;
  o.final_race = a.final_race;
  o.final_race_repeats = a.final_race_repeats;
  o.resample_top = a.resample_top;
  o.resample_rounds = a.resample_rounds;
  o.time = parse_time_mode(a.time, "--time");
  o.seed = a.seed;
  o.onboard = resolve_onboard(a.onboard).genome;
  o.fixed = parse_fixed_fields(a.fix);
  return o;  // --calibrate's rates are measured in cmd_evolve, on the missions
}

std::string seconds_text(double s) {
  if (s < 1) return fmt::format("{:.0f} ms", s * 1e3);
  if (s < 120) return fmt::format("{:.1f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

/// The live progress: one line rewritten with \r on a terminal, one line per
/// generation or phase step otherwise; each phase has its own line with the time left.
class Progress final : public EvolveObserver {
 public:
  Progress(const ProgrammerOptions& o, bool lead, bool enabled)
      : opt_(o), lead_(lead), on_(enabled), tty_(isatty(fileno(stdout)) != 0) {}
  void resumed(const std::string& file, int generation, const std::string& note) override {
    // A fallback to the previous checkpoint is said even with --quiet.
    if (lead_ && !note.empty()) fmt::print(stderr, "evoprog: note: {}\n", note);
    if (!on_) return;
    fmt::print("resumed      {} at generation {}\n", file, generation);
    std::fflush(stdout);
  }
  void phase(const std::string& name, int done, int total, double elapsed_s) override {
    if (!on_) return;
    if (name != phase_) {
      finish();
      phase_ = name;
    }
    const double left = done > 0 ? elapsed_s / done * (total - done) : -1;
    show(fmt::format("{} {}/{}  {}  left {}", name, done, total, seconds_text(elapsed_s),
                     left < 0 ? "?" : seconds_text(left)));
  }
  void generation(const GenerationRecord& r) override {
    if (!on_) return;
    double left = -1;
    if (opt_.budget_s > 0) left = std::max(0.0, opt_.budget_s - r.elapsed_s);
    if (opt_.generations > 0 && r.generation > 0) {
      const double est = r.elapsed_s / r.generation * (opt_.generations - r.generation);
      left = left < 0 ? est : std::min(left, est);
    }
    const std::string gens =
        opt_.generations > 0 ? fmt::format("{}/{}", r.generation, opt_.generations) : fmt::format("{}", r.generation);
    show(fmt::format("generation {}  best F_EP {:.4f}  success {:.2f}  F {:.4f}  {:.0f} evals/s  left {}", gens,
                     r.best_f_ep, r.best_success, r.best_fitness, r.evals_per_s, left < 0 ? "?" : seconds_text(left)));
  }
  void finish() {
    if (on_ && tty_ && width_ > 0) fmt::print("\n");
    width_ = 0;
  }

 private:
  void show(const std::string& line) {
    if (tty_) {
      fmt::print("\r{}{}", line, std::string(line.size() < width_ ? width_ - line.size() : 0, ' '));
      width_ = line.size();
    } else {
      fmt::print("{}\n", line);
    }
    std::fflush(stdout);
  }
  ProgrammerOptions opt_;
  bool lead_, on_, tty_;
  std::size_t width_ = 0;
  std::string phase_;
};

std::string constraint_vector(const Constraints& g) {
  return fmt::format("[{:.3g}, {:.3g}, {:.3g}, {:.3g}, {:.3g}]", g.climb, g.glide, g.min_height, g.no_fly, g.range);
}

void print_score(const char* label, const GenomeScore& s) {
  fmt::print("  {:<10} F_EP {:.4f}  F {:.4f}  success {:.2f}  violation {:.3g}  time {:.3g} s  ({} runs)\n", label,
             s.f_ep, s.raw_fitness, s.success, s.violation, s.time_s, s.runs);
}

}  // namespace

void add_evolution_flags(CLI::App& sub, EvolveArgs& a, bool adapt) {
  if (adapt) {
    a.budget = "60s";
    sub.add_option("scenario", a.scenarios, "Scenario file (format 1); the built-in default without")->expected(0, 1);
  } else {
    sub.add_option("scenario", a.scenarios, "Scenario files (format 1); each is one mission");
    sub.add_option("--preset", a.presets,
                   "Generate the scenarios from this preset (see evoprog scenario --list); may be repeated");
    sub.add_option("--preset-seeds", a.preset_seeds, "Seeds of each preset, A-B (e.g. 1-50); default 1");
  }
  sub.add_option("--missions", a.missions, "Missions per scenario: its own start/goal plus K-1 random pairs")
      ->capture_default_str();
  sub.add_option("--budget", a.budget,
                 "Wall-time limit of the whole run: the generations and the re-scoring of the finalists (kept in "
                 "reserve, estimated from each finalist's time per run; the re-scoring stops at the budget); 60s, "
                 "5m, 500ms or seconds (0 = none); given without --generations, the generations go on until it")
      ->capture_default_str()
      ->each([&a](const std::string&) { a.budget_given = true; });
  sub.add_option("--generations", a.generations,
                 "Outer generations (0 = until the budget); default 30, or until the budget when --budget is given");
  sub.add_option("--threads", a.threads, "Threads per process (0 = all cores)")->capture_default_str();
  sub.add_option("--seed", a.seed, "Master seed of the evolution")->capture_default_str();
  sub.add_option("--cluster", a.cluster, "Genomes in the software cluster")->capture_default_str();
  sub.add_option("--repeats", a.repeats, "Planning runs per genome and mission")->capture_default_str();
  sub.add_option("--final-repeats", a.final_repeats, "Fresh seeds per mission to re-score the best genomes")
      ->capture_default_str();
  sub.add_option("--final-candidates", a.final_candidates,
                 "How many of the best genomes are re-scored on fresh seeds; the best of them is reported")
      ->capture_default_str();
  sub.add_option("--final-race", a.final_race,
                 "The best re-scored genomes that race on --final-race-repeats more fresh seeds; the best over all "
                 "its fresh runs is reported (0 or 1 = no race)")
      ->capture_default_str();
  sub.add_option("--final-race-repeats", a.final_race_repeats,
                 "Fresh runs of each racer, spread over the missions (at least one per mission)")
      ->capture_default_str();
  sub.add_option("--resample-top", a.resample_top,
                 "Each generation, this many of the best genomes get more runs (0 = never)")
      ->capture_default_str();
  sub.add_option("--resample-rounds", a.resample_rounds, "At most this many extra blocks of --repeats runs per genome")
      ->capture_default_str();
  sub.add_option("--expected-time", a.expected_time, "E_t, the expected running time of a planner (e.g. 10ms)")
      ->capture_default_str();
  sub.add_option("--w1", a.w1, "W1 of F_EP (weight of the path quality F)")->capture_default_str();
  sub.add_option("--w2", a.w2, "W2 of F_EP (weight of the time F_t / E_t); W1 + W2 = 1")->capture_default_str();
  sub.add_option("--time", a.time, "How F_t is taken: model (reproducible) or measured (CPU time)")
      ->capture_default_str();
  sub.add_option("--onboard", a.onboard, "The on-board planner: a name (see evoprog planners) or a genome")
      ->capture_default_str();
  sub.add_option("--fix", a.fix,
                 "Hold a genome field in every genome: FIELD=N with names and value numbers as `genome explain` "
                 "prints them (e.g. --fix '#I=3' holds 40 individuals); may be repeated");
  sub.add_option("-o,--output", a.output, "Write the evolved planner here (planner.json)");
  sub.add_option("--log", a.log, "Write the convergence log here (CSV)");
  sub.add_option("--plot", a.plot, "Draw the convergence here (.svg or .png)");
  sub.add_option("--map", a.map, "Draw the original and the evolved planner's paths here (.svg or .png)");
  sub.add_option("--view", a.view, "Write the 3-D view of the original and the evolved planner's paths here (.html)");
  sub.add_option("--checkpoint", a.checkpoint, "Save the evolution's state here");
  sub.add_option("--checkpoint-every", a.checkpoint_every, "Save the state every K generations (and at the end)")
      ->capture_default_str();
  sub.add_flag("--resume", a.resume, "Continue from --checkpoint FILE");
  auto* calibrate =
      sub.add_flag("--calibrate", a.calibrate,
                   "Measure, on the missions to evolve, what an evaluation and operator work cost on this machine "
                   "and use it as the model time (written into planner.json; one process only); measured again "
                   "when the generations end, the faster machine's rates are kept");
  sub.add_option("--model-rates", a.model_rates,
                 "Use the rates of model time in this file (written by `evoprog calibrate`, e.g. on the machine that "
                 "will fly the planner): the same genome from the same seed and rates")
      ->excludes(calibrate);
  sub.add_flag("-q,--quiet", a.quiet, "Print only the result");
}

int cmd_evolve(const EvolveArgs& a, const ClusterContext& ctx, bool adapt) {
  const bool lead = ctx.rank == 0;
  // Everything is checked before the evolution starts, so that a bad flag costs nothing and writes nothing.
  for (const auto& [path, flag] : {std::pair{a.output, "--output"},
                                   {a.log, "--log"},
                                   {a.plot, "--plot"},
                                   {a.map, "--map"},
                                   {a.view, "--view"},
                                   {a.checkpoint, "--checkpoint"}})
    check_output_folder(path, flag);
  check_image_extension(a.plot, "--plot", "plot");
  check_image_extension(a.map, "--map", "map");
  check_view_extension(a.view, "--view");
  if (a.resume && a.checkpoint.empty()) throw ConfigError("--resume: give the --checkpoint FILE to resume from");
  if (a.calibrate && ctx.size > 1)
    throw ConfigError("--calibrate: one process only (each MPI process would measure its own machine)");
  ProgrammerOptions opt = build_options(a);
  const std::string onboard_name = resolve_onboard(a.onboard).name;
  EvolveRequest req;
  req.missions = build_missions(a.scenarios, a.presets, a.preset_seeds, a.missions, a.seed);
  // --calibrate: this machine's rates of model time, measured once, on the
  // missions to be evolved (planner/calibration.hpp).
  Calibration calibration;
  if (a.calibrate) {
    calibration = calibrate(req.missions.costs);
    opt.model_rates = calibration.rates;
  }
  if (!a.model_rates.empty()) opt.model_rates = load_rates_file(a.model_rates).rates;
  req.options = opt;
  req.threads = a.threads;
  req.cluster = ctx;
  req.checkpoint = a.checkpoint;
  req.checkpoint_every = a.checkpoint_every;
  req.resume = a.resume;
  req.onboard_name = onboard_name;
  req.rescore_onboard = adapt;
  req.cancel = &g_cancel;
  if (a.calibrate) {
    // Measured again once the generations end; the faster machine's rates win (EvolveRequest::recalibrate).
    req.calibration = calibration;
    req.recalibrate = [&costs = req.missions.costs] { return calibrate(costs); };
  }
  const EvolveMissions& m = req.missions;

  if (lead && !a.quiet) {
    fmt::print("scenarios    {}{}\n", describe(*m.scenarios[0]),
               m.scenarios.size() > 1 ? fmt::format(" and {} more", m.scenarios.size() - 1) : "");
    fmt::print("missions     {}   on-board {} {}   cluster {}   repeats {}   time {}   processes {}\n", m.costs.size(),
               onboard_name.empty() ? "genome" : onboard_name, genome_to_hex(opt.onboard), opt.cluster, opt.repeats,
               time_mode_name(opt.time), ctx.size);
    if (!opt.fixed.empty()) fmt::print("fixed        {}\n", fixed_fields_text(opt.fixed));
    if (a.calibrate)
      fmt::print("calibrated   {} (timed on {})\n", rates_text(opt.model_rates),
                 fmt::join(calibration.scenarios, ", "));
    if (!a.model_rates.empty()) fmt::print("model rates  {} (from {})\n", rates_text(opt.model_rates), a.model_rates);
    std::fflush(stdout);
  }

  InterruptGuard guard;
  // adapt: the on-board planner's run before the evolution.
  EvolutionRun original;
  const bool need_original = lead && (adapt || !a.map.empty() || !a.view.empty());
  if (need_original) original = run_as_evolved(opt.onboard, m.costs[0], opt);

  Progress progress(opt, lead, lead && !a.quiet);
  const Evolved ev = evolve(req, progress);
  progress.finish();
  const int sig = guard.signal();
  if (!lead) return ev.interrupted ? 128 + sig : 0;
  if (!ev.has_result) {
    fmt::print(stderr, "evoprog: interrupted by signal {} before the first generation was scored: nothing written\n",
               sig);
    return 128 + sig;
  }
  const PlannerFile& pf = ev.planner;
  const std::uint64_t best = pf.genome;
  const GenomeScore& rescored = pf.rescored;
  const GenomeScore& original_rescored = ev.onboard_rescored;
  if (ev.interrupted) {
    // Only the files that keep the work: the planner so far and the log (the checkpoint is written).
    std::vector<std::string> wrote;
    if (!a.output.empty()) save_planner_file(pf, a.output), wrote.push_back(a.output);
    if (!a.log.empty()) save_convergence_csv(ev.log, a.log), wrote.push_back(a.log);
    if (!a.checkpoint.empty()) wrote.push_back(a.checkpoint);
    std::string list;
    for (const auto& w : wrote) list += (list.empty() ? "" : ", ") + w;
    fmt::print("interrupted  by {} after {} complete generations; best so far {} (not re-scored)\n",
               guard.signal_name(), pf.generations, genome_to_hex(best));
    if (!wrote.empty()) fmt::print("wrote        {}\n", list);
    return 128 + sig;
  }

  EvolutionRun evolved;
  if (adapt || !a.map.empty() || !a.view.empty()) evolved = run_as_evolved(best, m.costs[0], pf.options);
  std::vector<std::string> wrote;
  if (!a.output.empty()) save_planner_file(pf, a.output), wrote.push_back(a.output);
  if (!a.log.empty()) save_convergence_csv(ev.log, a.log), wrote.push_back(a.log);
  if (!a.plot.empty()) {
    PlotOptions po;
    po.subtitle = fmt::format("{}{}, {} mission{}, cluster {}, seed {}, {} time", m.refs[0].name,
                              m.refs.size() > 1 ? fmt::format(" and {} more", m.refs.size() - 1) : "", m.costs.size(),
                              m.costs.size() == 1 ? "" : "s", opt.cluster, opt.seed, time_mode_name(opt.time));
    render_convergence(ev.log, po, a.plot);
    wrote.push_back(a.plot);
  }
  if (!a.map.empty()) {
    MapOptions mo;
    mo.title = fmt::format("{}: original and evolved planner", m.scenarios[0]->name);
    // The same genome gives the same path: say so, since the second path hides the first.
    const std::string evolved_label = best == opt.onboard ? "evolved (= original)" : "evolved";
    render_map(*m.scenarios[0], {{"original", original.outcome.waypoints}, {evolved_label, evolved.outcome.waypoints}},
               mo, a.map);
    wrote.push_back(a.map);
  }
  if (!a.view.empty()) {
    ViewOptions vo;
    vo.title = fmt::format("{}: original and evolved planner", m.scenarios[0]->name);
    const std::string evolved_label = best == opt.onboard ? "evolved (= original)" : "evolved";
    write_view(*m.scenarios[0],
               {{"original", original.outcome.waypoints, original.outcome.eval},
                {evolved_label, evolved.outcome.waypoints, evolved.outcome.eval}},
               vo, a.view);
    wrote.push_back(a.view);
  }

  fmt::print("evolved      {}  after {} generations, {} evaluations, {:.1f} s\n", genome_to_hex(best), pf.generations,
             ev.evaluations, ev.log.empty() ? 0.0 : ev.log.back().elapsed_s);
  fmt::print("             {}\n", genome_to_string(best));
  print_score("evolution", pf.evolution);
  print_score("rescored", rescored);
  if (ev.recalibration)
    fmt::print("recalibrated {} (its runs {:.0f} ms; the first calibration's {:.0f} ms, {}): {}\n",
               rates_text(ev.recalibration->rates), ev.recalibration->planner_s * 1e3, calibration.planner_s * 1e3,
               rates_text(calibration.rates),
               ev.recalibrated ? "the re-scoring and the planner file took the second rates"
                               : "the first calibration's rates kept");
  if (adapt) {
    fmt::print("\nPerformance measures on {} (one run each; SR and mean F over {} fresh seeds per mission; time: {})\n",
               m.scenarios[0]->name, opt.final_repeats, time_mode_name(opt.time));
    fmt::print("{:<10} {:<42} {:>9} {:>10} {:>8} {:>6} {:>9}\n", "planner", "constraints [g1, g2, g3, h1, h2]",
               "fitness", "time (s)", "success", "SR", "mean F");
    const auto row = [](const char* name, const EvolutionRun& r, const GenomeScore& s) {
      const Evaluation& e = r.outcome.eval;
      fmt::print("{:<10} {:<42} {:>9.4f} {:>10.4g} {:>8} {:>6.2f} {:>9.4f}\n", name, constraint_vector(e.g), e.fitness,
                 r.time_s, e.success ? "yes" : "no", s.success, s.raw_fitness);
    };
    row("original", original, original_rescored);
    row("evolved", evolved, rescored);
  }
  if (!wrote.empty()) {
    std::string list;
    for (const auto& w : wrote) list += (list.empty() ? "" : ", ") + w;
    fmt::print("wrote        {}\n", list);
  }
  return 0;
}

void add_calibrate(CLI::App& app) {
  struct Args {
    std::vector<std::string> scenarios, presets;
    std::string preset_seeds, output;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "calibrate",
      "Measure this machine's rates of model time on the scenarios and write them for `evolve --model-rates`");
  sub->add_option("scenario", a->scenarios, "Scenario files (format 1); the built-in default without");
  sub->add_option("--preset", a->presets, "Generate the scenarios from this preset; may be repeated");
  sub->add_option("--preset-seeds", a->preset_seeds, "Seeds of each preset, A-B (e.g. 1-50); default 1");
  sub->add_option("-o,--output", a->output, "Write the rates here (JSON, docs/formats.md \"Rates file\")");
  sub->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  sub->callback([a] {
    guarded([&] {
      check_output_folder(a->output, "--output");
      std::vector<std::shared_ptr<const CostModel>> costs;
      if (!a->scenarios.empty() || !a->presets.empty())
        costs = build_missions(a->scenarios, a->presets, a->preset_seeds, 1, 1).costs;
      const Calibration c = calibrate(costs);
      if (!a->output.empty()) save_rates_file({c.rates, c.scenarios, EVOPROG_VERSION}, a->output);
      if (!a->quiet) {
        fmt::print("calibrated   {}\n", rates_text(c.rates));
        fmt::print("timed on     {} ({:.2f} s of planner runs)\n", fmt::join(c.scenarios, ", "), c.planner_s);
        if (!a->output.empty()) fmt::print("wrote        {}\n", a->output);
      }
      return 0;
    });
  });
}

}  // namespace evoprog::cli
