// The benchmark suites (docs/bench.md): the paper's experiment groups
// (section V) at equal budgets, their runs, their statistics and their report.
#include "evoprog/bench/suite.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <type_traits>

#include "evoprog/api/plan.hpp"
#include "evoprog/bench/charts.hpp"
#include "evoprog/bench/stats.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/map.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/report/plot.hpp"
#include "evoprog/report/view.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog::bench {

namespace fs = std::filesystem;

const std::vector<std::string>& suite_names() {
  static const std::vector<std::string> n = {"density", "terrain", "missions", "comparison", "all"};
  return n;
}

std::string default_data_dir() {
  if (const char* e = std::getenv("EVOPROG_DATA")) return e;
  return EVOPROG_DATA_DIR;
}

SuiteOptions quick_options(SuiteOptions o) {
  o.runs = 4;
  o.anytime_runs = 3;
  o.evolve_budget_s = 6;
  o.quick = true;
  return o;
}

namespace {

// ---------------------------------------------------------------- the suites

/// The paper's single-run figures of one map (Tables "Performances Measures
/// Under Changing Obstacles", "... Under different terrains", "Average
/// Performances Measures with different missions").
struct PaperPair {
  std::string original_constraint, evolved_constraint;
  double original_fitness = 0, original_time = 0, evolved_fitness = 0, evolved_time = 0;
};

struct ScenarioDef {
  std::string label;   ///< the paper's name of the map
  std::string file;    ///< under data/paper ("" for a preset)
  std::string preset;  ///< a preset name ("" for a file)
  std::optional<PaperPair> paper;
};

const std::vector<ScenarioDef>& density_maps() {
  static const std::vector<ScenarioDef> d = {
      {"sparse", "density-sparse.json", "", PaperPair{"[0,0,0,0,0]", "[0,0,0,0,0]", 0.56, 0.27, 0.38, 0.13}},
      {"not too much", "density-moderate.json", "", PaperPair{"[0,0,0,0,0]", "[0,0,0,0,0]", 0.64, 0.38, 0.38, 0.09}},
      {"a bit more", "density-more.json", "", PaperPair{"[0,0,0,1,0]", "[0,0,0,0,0]", 0.52, 0.44, 0.41, 0.12}},
      {"dense", "density-dense.json", "", PaperPair{"[0,0,0,3,0]", "[0,0,0,0,0]", 1.38, 0.58, 0.61, 0.67}},
  };
  return d;
}

const std::vector<ScenarioDef>& terrain_maps() {
  static const std::vector<ScenarioDef> d = {
      {"basic scenario", "terrain-1.json", "", PaperPair{"[0,0,0,0,0]", "[0,0,0,0,0]", 0.89, 0.24, 0.53, 0.09}},
      {"high mountain", "terrain-2.json", "", PaperPair{"[0,0.2,0.2,0,0]", "[0,0,0,0,0]", 1.02, 0.25, 0.63, 0.14}},
      {"canyon", "terrain-3.json", "", PaperPair{"[0,0,0.1,0,0]", "[0,0,0,0,0]", 0.51, 0.24, 0.37, 0.14}},
      {"hills", "terrain-4.json", "", PaperPair{"[0,0,0.4,0,0]", "[0,0,0,0,0]", 1.21, 0.24, 0.55, 0.18}},
  };
  return d;
}

/// Table "Average Performances Measures with different missions": summed constraint, fitness, time.
const std::vector<ScenarioDef>& mission_maps() {
  static const std::vector<ScenarioDef> d = {
      {"sparse", "density-sparse.json", "", PaperPair{"0.95", "0", 0.75, 0.28, 0.28, 0.19}},
      {"not too much", "density-moderate.json", "", PaperPair{"1.52", "0", 0.89, 0.28, 0.48, 0.12}},
      {"a bit more", "density-more.json", "", PaperPair{"3.52", "0.3", 0.65, 0.52, 0.51, 0.23}},
      {"dense", "density-dense.json", "", PaperPair{"7.49", "0.6", 1.43, 0.48, 0.91, 0.75}},
  };
  return d;
}

const std::vector<ScenarioDef>& comparison_maps() {
  static const std::vector<ScenarioDef> d = {
      {"Case 1", "", "case1", {}}, {"Case 2", "", "case2", {}},           {"Case 3", "", "case3", {}},
      {"Case 4", "", "case4", {}}, {"random-1", "random-1.json", "", {}}, {"random-2", "random-2.json", "", {}},
  };
  return d;
}

/// Table "Statistical Results of Different Algorithms": SR per case, mean AF and AT.
struct PaperComparison {
  std::string planner;
  double sr[4];
  double mean_sr, mean_af, mean_at;
};
const std::vector<PaperComparison>& paper_comparison() {
  static const std::vector<PaperComparison> p = {
      {"ga", {67, 60, 86, 49}, 65.5, 1.515, 0.2275},      {"cipso", {25, 20, 15, 6}, 16.5, 0.7625, 0.6375},
      {"hhpso", {69, 66, 86, 75}, 74, 1.56, 0.23},        {"jade", {37, 23, 32, 11}, 25.75, 0.545, 0.6325},
      {"cipde", {76, 72, 50, 35}, 58.25, 1.4325, 0.6775}, {"mwps", {32, 52, 37, 23}, 36, 0.5475, 1.0775},
      {"hsgwo", {55, 50, 25, 12}, 35.5, 0.88, 1.7},       {"EP", {95, 96, 100, 95}, 96.5, 1.19, 0.2925},
  };
  return p;
}

std::shared_ptr<const Scenario> load_def(const ScenarioDef& d, const SuiteOptions& opt) {
  if (!d.preset.empty()) return std::make_shared<const Scenario>(generate_preset(d.preset, 1));
  const fs::path p = fs::path(opt.data_dir.empty() ? default_data_dir() : opt.data_dir) / "paper" / d.file;
  if (!fs::exists(p))
    throw InputError(
        fmt::format("bench: map {} not found (give --data DIR, the folder that holds paper/)", p.string()));
  return std::make_shared<const Scenario>(load_scenario(p.string()));
}

// ---------------------------------------------------------------- planners

/// One row of a suite's tables.
struct Row {
  std::string name;
  std::shared_ptr<const PathPlanner> native;   ///< as registered (or as evolved)
  std::shared_ptr<const PathPlanner> uniform;  ///< the paper's uniform budget (see uniform_spec)
  PlanBudget uniform_budget;
  std::uint64_t genome = 0;  ///< EP rows
};

/// The uniform budget of section V.B: one population of 40 individuals, 100 generations.
PlannerSpec uniform_spec(PlannerSpec s) {
  s.populations = 0;
  s.individuals = 3;
  s.end = EndKind::Generations;
  s.end_param = 4;
  return s;
}
FixedFields uniform_fields() { return parse_fixed_fields({"#P=0", "#I=3", "End=0", "End_param=4"}); }
constexpr long kUniformEvaluations = 40 * 101;
/// Missions per map drawn by the missions suite (the paper's figure shows four).
constexpr int kMissionsShown = 4;

Row registry_row(const NamedPlanner& np) {
  Row r;
  r.name = np.name;
  r.native = make_path_planner(np);
  if (np.is_peer()) {
    r.uniform = np.peer;
    r.uniform_budget.ending = EndingOverride{EndKind::Generations, 1 << 30, 0};
    r.uniform_budget.extra.max_evaluations = kUniformEvaluations;
  } else {
    r.uniform = std::make_shared<const GenomePlanner>(np.name, uniform_spec(np.spec));
    r.uniform_budget.ending = EndingOverride{EndKind::Generations, 100, 0};
  }
  return r;
}

// ---------------------------------------------------------------- EP

struct Evolved {
  std::uint64_t genome = 0;
  ProgrammerOptions opt;
  PlannerFile file;
  std::vector<GenerationRecord> log;
};

Evolved evolve_on(const std::vector<std::shared_ptr<const CostModel>>& missions, const ScenarioRef& ref,
                  const SuiteOptions& opt, const FixedFields& fixed, std::uint64_t seed, const std::atomic<bool>& stop,
                  const std::function<void(double)>& tick) {
  ProgrammerOptions o;
  o.cluster = 16;
  o.generations = 0;
  o.budget_s = opt.evolve_budget_s;
  o.final_repeats = opt.quick ? 6 : 30;
  o.final_candidates = opt.quick ? 4 : 16;
  o.final_race_repeats = opt.quick ? 6 : 100;
  o.seed = seed;
  o.onboard = encode(find_planner("ga").spec);
  o.fixed = fixed;
  auto evaluator = make_thread_evaluator(missions, o, opt.threads);
  Programmer prog(o, *evaluator);
  prog.set_cancel(&stop);
  prog.run([&](const GenerationRecord& r) { tick(r.elapsed_s); });
  if (prog.interrupted() || stop.load()) return {};  // the suite stops; nothing of this evolution is kept
  // The re-scoring of the finalists is inside the budget (Programmer::done);
  // the progress line keeps counting through it.
  const double evolved_s = prog.log().empty() ? 0.0 : prog.log().back().elapsed_s;
  const auto t0 = std::chrono::steady_clock::now();
  const auto [best, rescored] = prog.finalize(o.final_candidates, o.final_repeats, [&](int, int) {
    tick(evolved_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
  Evolved e;
  e.genome = best;
  e.opt = o;
  e.log = prog.log();
  PlannerFile& pf = e.file;
  pf.name = fixed.empty() ? "EP" : "EP (uniform)";
  pf.genome = best;
  pf.onboard = o.onboard;
  pf.onboard_name = "ga";
  pf.evolution = prog.score_of(best);
  pf.rescored = rescored;
  pf.master_seed = o.seed;
  pf.rescore_seed = prog.rescore_seed();
  pf.scenarios = {ref};
  pf.missions = static_cast<int>(missions.size());
  pf.generations = prog.generation();
  pf.options = o;
  pf.version = EVOPROG_VERSION;
  return e;
}

Row ep_row(const Evolved& e) {
  Row r;
  r.name = "EP";
  r.genome = e.genome;
  r.native = std::make_shared<const GenomePlanner>("EP", decode(e.genome), run_limit(e.opt), run_clock(e.opt));
  r.uniform = std::make_shared<const GenomePlanner>("EP", uniform_spec(decode(e.genome)));
  r.uniform_budget.ending = EndingOverride{EndKind::Generations, 100, 0};
  return r;
}

/// A planner file given as a row (`--planner FILE.json`, e.g. `evoprog tune`'s
/// or another evolution's): named by the file's stem; native as `plan
/// --planner-file` runs it (its evolved run limit and clock), uniform as EP's.
Row file_row(const std::string& path) {
  PlannerChoice choice;
  choice.planner_file = path;
  const ResolvedPlanner rp = resolve_planner(choice);  // InputError naming the file
  const PlannerFile pf = load_planner_file(path);
  Row r;
  r.name = fs::path(path).stem().string();
  r.native = rp.planner;
  r.uniform = std::make_shared<const GenomePlanner>(r.name, uniform_spec(decode(pf.genome)));
  r.uniform_budget.ending = EndingOverride{EndKind::Generations, 100, 0};
  return r;
}

bool is_planner_file(const std::string& name) { return name.size() > 5 && name.ends_with(".json"); }

/// A row of `--planner NAME`: a registry planner or a planner file.
Row planner_row(const std::string& name) {
  return is_planner_file(name) ? file_row(name) : registry_row(find_planner(name));
}

/// Evolved planners by scenario, shared between the suites of one `bench all`
/// (the missions suite flies the density suite's planners, as the paper).
using EvolvedCache = std::map<std::string, Evolved>;

// ---------------------------------------------------------------- runs

struct Job {
  const PathPlanner* planner = nullptr;
  std::shared_ptr<const CostModel> cost;
  PlanBudget budget;
  RunRecord rec;
  bool done = false;  ///< run, or taken from a resumed runs.csv; false: not run (the suite was interrupted)
};

Job make_job(const PathPlanner* planner, std::shared_ptr<const CostModel> cost, const PlanBudget& budget,
             RunRecord rec) {
  Job j;
  j.planner = planner;
  j.cost = std::move(cost);
  j.budget = budget;
  j.rec = std::move(rec);
  return j;
}

/// Runs the jobs on `threads` threads (0: all cores), reporting progress. Once
/// `stop` is set no job starts; the runs under way finish (Job::done). Jobs
/// already done (taken from a resumed runs.csv) are skipped.
void run_jobs(std::vector<Job>& jobs, int threads, const std::atomic<bool>& stop,
              const std::function<void(long, long)>& tick) {
  std::atomic<long> done{
      static_cast<long>(std::count_if(jobs.begin(), jobs.end(), [](const Job& j) { return j.done; }))};
  std::mutex mu;
  auto last = std::chrono::steady_clock::now();
  const long total = static_cast<long>(jobs.size());
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t i) {
      Job& j = jobs[i];
      if (j.done || stop.load(std::memory_order_relaxed)) return;
      const PlanOutcome o = j.planner->plan(j.cost, plan_run_seed(j.rec.seed), j.budget);
      RunRecord& r = j.rec;
      r.eval = o.eval;
      r.strict_success = is_strict_success(o.eval);
      r.wall_s = o.wall_s;
      r.model_s = o.model_s;
      r.evaluations = o.evaluations;
      r.generations = o.generations;
      r.status = to_string(o.status);
      j.done = true;
      const long d = ++done;
      const std::lock_guard lock(mu);
      const auto now = std::chrono::steady_clock::now();
      if (d == total || now - last > std::chrono::milliseconds(500)) {
        last = now;
        tick(d, total);
      }
    });
  });
}

std::uint64_t run_seed(const SuiteOptions& opt, std::uint64_t scenario_tag, int run) {
  return derive_seed(opt.seed, {0x42454E43ULL, scenario_tag, static_cast<std::uint64_t>(run)});
}

/// The budget of the equal-time and anytime runs: the running-time ending
/// criterion at s seconds of wall time (docs/bench.md, "Budgets").
PlanBudget timed(double s) {
  PlanBudget b;
  b.ending = EndingOverride{EndKind::Time, 0, s};
  b.clock = ClockKind::Wall;
  b.extra.max_evaluations = 1L << 40;  // peers: the time limit alone, not their default evaluation budget
  return b;
}

// ---------------------------------------------------------------- summaries

struct Summary {
  stats::Proportion sr, strict;
  stats::Quartiles f;
  double mean_f = 0, mean_wall = 0, median_wall = 0, mean_evals = 0, mean_violation = 0;
  double p_u = 1, p_fisher = 1;  ///< against EP in the same mode
  std::vector<double> fitness;
  int n = 0;
};

Summary summarise(const std::vector<const RunRecord*>& rs) {
  Summary s;
  int k = 0, ks = 0;
  std::vector<double> wall;
  for (const RunRecord* r : rs) {
    k += r->eval.success ? 1 : 0;
    ks += r->strict_success ? 1 : 0;
    s.fitness.push_back(r->eval.fitness);
    wall.push_back(r->wall_s);
    s.mean_evals += static_cast<double>(r->evaluations);
    s.mean_violation += r->eval.g.total();
  }
  s.n = static_cast<int>(rs.size());
  s.sr = stats::wilson(k, s.n);
  s.strict = stats::wilson(ks, s.n);
  if (s.n > 0) {
    s.f = stats::quartiles(s.fitness);
    s.mean_f = stats::mean(s.fitness);
    s.mean_wall = stats::mean(wall);
    s.median_wall = stats::quartiles(wall).median;
    s.mean_evals /= s.n;
    s.mean_violation /= s.n;
  }
  return s;
}

std::vector<const RunRecord*> select(const std::vector<RunRecord>& runs, const std::string& scenario,
                                     const std::string& planner, const std::string& mode, double limit = -1) {
  std::vector<const RunRecord*> out;
  for (const auto& r : runs)
    if (r.scenario == scenario && r.planner == planner && r.mode == mode && (limit < 0 || r.limit_s == limit))
      out.push_back(&r);
  return out;
}

std::string pct(const stats::Proportion& p) {
  return fmt::format("{:.0f} [{:.0f}, {:.0f}]", 100 * p.p, 100 * p.lo, 100 * p.hi);
}
std::string pval(double p) { return p < 0.001 ? "<0.001" : fmt::format("{:.3f}", p); }
std::string constraint_vector(const Constraints& g) {
  return fmt::format("[{:.2g},{:.2g},{:.2g},{:.2g},{:.2g}]", g.climb, g.glide, g.min_height, g.no_fly, g.range);
}

std::string machine_text() {
  std::string cpu = "unknown CPU";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  return fmt::format("{}, {} hardware threads", cpu, std::thread::hardware_concurrency());
}

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

std::string peers_text() {
  std::string s;
  for (const auto& p : named_planners())
    if (p.is_peer()) s += (s.empty() ? "" : ", ") + p.name;
  return s.empty() ? "none (pagmo2 and OMPL peers were not built)" : s;
}

/// The per-planner statistics table of one scenario and mode.
std::string stats_table(const std::vector<RunRecord>& runs, const std::string& scenario,
                        const std::vector<std::string>& planners, const std::string& mode, double limit = -1) {
  const Summary ep = summarise(select(runs, scenario, "EP", mode, limit));
  std::string t =
      "| planner | SR % [95 % CI] | strict SR % [95 % CI] | median F [IQR] | AF | mean violation | AT ms (median) | "
      "evaluations | U test p vs EP | Fisher p vs EP |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& name : planners) {
    const auto rs = select(runs, scenario, name, mode, limit);
    if (rs.empty()) continue;
    Summary s = summarise(rs);
    const bool is_ep = name == "EP";
    if (!is_ep && ep.n > 0) {
      s.p_u = stats::mann_whitney_p(s.fitness, ep.fitness);
      s.p_fisher = stats::fisher_exact_p(s.sr.k, s.n, ep.sr.k, ep.n);
    }
    t += fmt::format(
        "| {} | {} | {} | {:.3f} [{:.3f}, {:.3f}] | {:.3f} | {:.3g} | {:.1f} ({:.1f}) | {:.0f} | {} | {} |\n",
        is_ep ? "**EP**" : name, pct(s.sr), pct(s.strict), s.f.median, s.f.q1, s.f.q3, s.mean_f, s.mean_violation,
        1e3 * s.mean_wall, 1e3 * s.median_wall, s.mean_evals, is_ep ? "" : pval(s.p_u), is_ep ? "" : pval(s.p_fisher));
  }
  return t;
}

/// The goals of issue 8, checked on this run's figures: EP's SR >= 99 %; at
/// equal time its SR the best and its mean F the lowest of every row.
std::string goals_text(const std::vector<RunRecord>& runs, const std::vector<std::string>& scenarios,
                       const std::vector<std::string>& planners) {
  std::string t =
      "| map | EP SR % (native) | >= 99 %? | equal time: best SR? | equal time: lowest mean F? | uniform: best SR? | "
      "EP beats the original in mean F and violation? | the general planner: beats the original in mean F? falls "
      "below EP in mean F? in violation? |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const auto& sc : scenarios) {
    const Summary ep = summarise(select(runs, sc, "EP", "native"));
    const auto best_of = [&](const std::string& mode, bool by_sr) {
      const Summary e = summarise(select(runs, sc, "EP", mode));
      std::string beaten;
      for (const auto& p : planners) {
        if (p == "EP") continue;
        const auto rs = select(runs, sc, p, mode);
        if (rs.empty()) continue;
        const Summary s = summarise(rs);
        if (by_sr ? s.sr.p > e.sr.p : s.mean_f < e.mean_f)
          beaten += fmt::format("{}{} ({})", beaten.empty() ? "" : ", ", p,
                                by_sr ? fmt::format("{:.0f} %", 100 * s.sr.p) : fmt::format("{:.3f}", s.mean_f));
      }
      if (e.n == 0) return std::string("-");
      return beaten.empty() ? std::string("yes") : "no: " + beaten;
    };
    // The paper's own comparisons in its density and terrain tables, at the
    // native budgets: the evolved planner better than the original (the
    // on-board GA) in fitness and in constraints; the general planner (hhpso,
    // evolved over 100 scenarios) better than the original and worse than the
    // map's own evolved planner.
    const auto yes = [](bool b) { return b ? "yes" : "no"; };
    const Summary ga = summarise(select(runs, sc, "ga", "native"));
    const Summary gp = summarise(select(runs, sc, "hhpso", "native"));  // n = 0 when not a row
    std::string vs_original = "-", general = "-";
    if (ga.n > 0 && ep.n > 0)
      vs_original = fmt::format("{}: F {:.3f} vs {:.3f}, violation {:.3g} vs {:.3g}",
                                yes(ep.mean_f < ga.mean_f && ep.mean_violation < ga.mean_violation), ep.mean_f,
                                ga.mean_f, ep.mean_violation, ga.mean_violation);
    if (gp.n > 0 && ga.n > 0 && ep.n > 0)
      general = fmt::format("{}, {}, {}: F {:.3f} vs ga {:.3f}, EP {:.3f}; violation {:.3g} vs EP {:.3g}",
                            yes(gp.mean_f < ga.mean_f), yes(ep.mean_f < gp.mean_f),
                            yes(ep.mean_violation < gp.mean_violation), gp.mean_f, ga.mean_f, ep.mean_f,
                            gp.mean_violation, ep.mean_violation);
    t += fmt::format("| {} | {:.0f} | {} | {} | {} | {} | {} | {} |\n", sc, 100 * ep.sr.p,
                     ep.sr.p >= 0.99 ? "yes" : fmt::format("no (by {:.0f} points)", 100 * (0.99 - ep.sr.p)),
                     best_of("equal-time", true), best_of("equal-time", false), best_of("uniform", true), vs_original,
                     general);
  }
  return t;
}

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '-';
  return o;
}

// ---------------------------------------------------------------- one suite

class SuiteRun {
 public:
  SuiteRun(std::string suite, const SuiteOptions& opt, EvolvedCache& cache)
      : suite_(std::move(suite)), opt_(opt), cache_(cache), stop_(opt.cancel != nullptr ? opt.cancel : &own_stop_) {
    t0_ = std::chrono::steady_clock::now();
    folder_ = (fs::path(opt_.output_dir) / suite_).string();
    // Unknown names and unreadable planner files fail before any work (and before the folder is made).
    if (opt_.planners.empty()) {
      for (const auto& np : named_planners()) rows_.push_back(registry_row(np));
    } else {
      for (const auto& n : opt_.planners) rows_.push_back(planner_row(n));
    }
    if (opt_.resume && fs::exists(fs::path(folder_) / "runs.csv"))
      for (RunRecord& r : read_runs_csv((fs::path(folder_) / "runs.csv").string())) {
        if (r.suite != suite_) continue;
        const std::string k = run_key(r);
        resumed_.emplace(k, std::move(r));
      }
    fs::create_directories(folder_);
  }

  SuiteResult run() {
    if (suite_ == "missions")
      run_missions();
    else
      run_maps(suite_ == "density" ? density_maps() : suite_ == "terrain" ? terrain_maps() : comparison_maps());
    write_common();
    SuiteResult r;
    r.suite = suite_;
    r.folder = folder_;
    r.runs = runs_;
    r.files = files_;
    return r;
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

  void report(const std::string& scenario, const std::string& phase, long done, long total) {
    if (!opt_.progress) return;
    Progress p{suite_, scenario, phase, done, total, elapsed(), -1};
    // The remaining work in run-equivalents: the evolutions left and the runs left.
    const double per_map = elapsed() / std::max(1e-9, static_cast<double>(maps_done_) + fraction_);
    if (maps_done_ + fraction_ > 0.05) p.left_s = per_map * (maps_total_ - maps_done_ - fraction_);
    if (progress_error_) return;
    try {
      opt_.progress(p);
    } catch (...) {
      // A callback that throws (Python's KeyboardInterrupt) stops the suite like
      // the cancel flag: the runs done are written, then the exception goes on.
      progress_error_ = std::current_exception();
      stop_->store(true);
    }
  }

  /// After a phase: when the suite was asked to stop, writes runs.csv with
  /// every run completed so far (nothing else: the report and figures would
  /// show a part as the whole) and throws the callback's exception or Interrupted.
  void stop_if_interrupted() {
    if (!stop_->load()) return;
    write_common();
    if (progress_error_) std::rethrow_exception(progress_error_);
    throw Interrupted(folder_, runs_.size());
  }

  std::vector<Row> rows(const Evolved& ep) const {
    std::vector<Row> out = rows_;
    out.push_back(ep_row(ep));
    return out;
  }

  void add_file(const std::string& f) { files_.push_back(f); }

  Evolved evolve(const std::shared_ptr<const Scenario>& sc, const std::shared_ptr<const CostModel>& cost,
                 const std::string& label, bool uniform, std::uint64_t tag) {
    const std::string phase = uniform ? "evolve (uniform)" : "evolve";
    // --evolve-missions K (the missions suite): the map's own mission and K-1
    // random ones, on seeds apart from the missions it is flown on.
    const int k_missions = suite_ == "missions" ? std::max(1, opt_.evolve_missions) : 1;
    const auto key =
        sc->name + (uniform ? "/uniform" : "") + (k_missions > 1 ? fmt::format("/{} missions", k_missions) : "");
    if (auto it = evolved_cache().find(key); it != evolved_cache().end()) return it->second;
    const std::string base = slug(label) + (uniform ? "-evolved-uniform" : "-evolved");
    const std::uint64_t seed = derive_seed(opt_.seed, {0x45564F4CULL, tag, uniform ? 1ULL : 0ULL});
    if (opt_.resume) {
      if (auto e = resumed_evolution(base, seed)) {
        evolved_cache()[key] = *e;
        return *e;
      }
    }
    std::vector<std::shared_ptr<const CostModel>> missions{cost};
    for (int k = 1; k < k_missions; ++k) {
      const auto [start, goal] =
          random_start_goal(*sc, derive_seed(opt_.seed, {0x45564D49ULL, tag, static_cast<std::uint64_t>(k)}));
      missions.push_back(make_cost_model(std::make_shared<const Mission>(sc, start, goal)));
    }
    Evolved e = evolve_on(missions, {sc->name, label}, opt_, uniform ? uniform_fields() : FixedFields{}, seed, *stop_,
                          [&](double s) {
                            fraction_ = (uniform ? 0.25 : 0.0) + 0.25 * std::min(1.0, s / opt_.evolve_budget_s);
                            report(label, phase, static_cast<long>(s), static_cast<long>(opt_.evolve_budget_s));
                          });
    stop_if_interrupted();
    save_planner_file(e.file, (fs::path(folder_) / (base + ".json")).string());
    add_file(base + ".json");
    if (!e.log.empty()) {
      PlotOptions po;
      po.title = fmt::format("EP's convergence on {}{}", label, uniform ? " (uniform budget)" : "");
      po.subtitle = fmt::format("cluster {}, {:.0f} s, seed {}, model time", e.opt.cluster, e.opt.budget_s, e.opt.seed);
      render_convergence(e.log, po, (fs::path(folder_) / (base + "-convergence.svg")).string());
      add_file(base + "-convergence.svg");
    }
    evolved_cache()[key] = e;
    return e;
  }

  std::map<std::string, Evolved>& evolved_cache() const { return cache_; }

  /// --resume: the evolution of a planner file this suite wrote before it was
  /// interrupted (its convergence log is not kept; its figure stays); nullopt
  /// when there is none. A file of other settings is refused.
  std::optional<Evolved> resumed_evolution(const std::string& base, std::uint64_t seed) {
    const fs::path file = fs::path(folder_) / (base + ".json");
    if (!fs::exists(file)) return std::nullopt;
    const PlannerFile pf = load_planner_file(file.string());
    if (pf.master_seed != seed || pf.options.budget_s != opt_.evolve_budget_s)
      throw ConfigError(
          fmt::format("{}: written with other settings (seed {}, budget {:g} s; this suite: seed {}, "
                      "budget {:g} s): resume with the same --seed and --budget, or use a new --output",
                      file.string(), pf.master_seed, pf.options.budget_s, seed, opt_.evolve_budget_s));
    Evolved e;
    e.genome = pf.genome;
    e.opt = pf.options;
    e.opt.onboard = pf.onboard;
    e.file = pf;
    add_file(base + ".json");
    if (fs::exists(fs::path(folder_) / (base + "-convergence.svg"))) add_file(base + "-convergence.svg");
    return e;
  }

  /// --resume: marks done the jobs whose run is in the resumed runs.csv (same
  /// scenario, planner, mode, anytime limit and run), with its record.
  void take_resumed(std::vector<Job>& jobs) const {
    for (Job& j : jobs) {
      const auto it = resumed_.find(run_key(j.rec));
      if (it == resumed_.end()) continue;
      if (it->second.seed != j.rec.seed)
        throw ConfigError(fmt::format(
            "{}/runs.csv: run {} of {} ({}) on {} has seed {}, this suite's is {}: written with other settings; "
            "resume with the same --seed, or use a new --output",
            folder_, j.rec.run, j.rec.planner, j.rec.mode, j.rec.scenario, it->second.seed, j.rec.seed));
      j.rec = it->second;
      j.done = true;
    }
  }

  /// A run's identity in runs.csv. Equal-time limits derive from measured
  /// times, so they are not part of it; anytime limits are the fixed ladder.
  static std::string run_key(const RunRecord& r) {
    return fmt::format("{}\x1f{}\x1f{}\x1f{}\x1f{}", r.scenario, r.planner, r.mode,
                       r.mode == "anytime" ? fmt::format("{:g}", r.limit_s) : std::string(), r.run);
  }

  /// The record of run `run` of row `r` on map `label` (scenario tag `tag`,
  /// which the run's seed derives from), flying mission `m`.
  RunRecord record(const std::string& label, const Row& r, const std::string& mode, double limit, int run,
                   std::uint64_t tag, const Mission& m) const {
    RunRecord rec;
    rec.suite = suite_;
    rec.scenario = label;
    rec.planner = r.name;
    rec.mode = mode;
    rec.limit_s = limit;
    rec.run = run;
    rec.seed = run_seed(opt_, tag, run);
    rec.start_x = m.start().x;
    rec.start_y = m.start().y;
    rec.goal_x = m.goal().x;
    rec.goal_y = m.goal().y;
    return rec;
  }

  /// EP's native runs stand in its equal-time row: its runs take T by
  /// definition. (Copied first: appending to runs_ would move the records
  /// that select() points at.)
  void add_ep_equal_time(const std::string& label, double t_equal) {
    std::vector<RunRecord> copies;
    for (const auto* r : select(runs_, label, "EP", "native")) {
      copies.push_back(*r);
      copies.back().mode = "equal-time";
      copies.back().limit_s = t_equal;
    }
    runs_.insert(runs_.end(), copies.begin(), copies.end());
  }

  void run_maps(const std::vector<ScenarioDef>& defs) {
    maps_total_ = static_cast<double>(defs.size());
    const bool has_uniform = true;
    for (std::size_t si = 0; si < defs.size(); ++si) {
      const ScenarioDef& d = defs[si];
      fraction_ = 0;
      auto sc = load_def(d, opt_);
      auto cost = make_cost_model(std::make_shared<const Mission>(sc));
      labels_.push_back(d.label);
      const Evolved ep = evolve(sc, cost, d.label, false, si);
      const Evolved ep_uniform = evolve(sc, cost, d.label, true, si);
      std::vector<Row> rs = rows(ep);
      Row& epr = rs.back();
      epr.uniform = std::make_shared<const GenomePlanner>("EP", uniform_spec(decode(ep_uniform.genome)));
      if (planner_names_.empty())
        for (const auto& r : rs) planner_names_.push_back(r.name);
      const auto base = [&](const Row& r, const std::string& mode, double limit, int run) {
        return record(d.label, r, mode, limit, run, si, cost->mission());
      };
      // Phase 1: native and uniform budgets.
      std::vector<Job> jobs;
      for (const Row& r : rs)
        for (int k = 0; k < opt_.runs; ++k) {
          jobs.push_back(make_job(r.native.get(), cost, PlanBudget{}, base(r, "native", 0, k)));
          if (has_uniform) jobs.push_back(make_job(r.uniform.get(), cost, r.uniform_budget, base(r, "uniform", 0, k)));
        }
      take_resumed(jobs);
      run_jobs(jobs, opt_.threads, *stop_, [&](long a, long b) {
        fraction_ = 0.5 + 0.25 * static_cast<double>(a) / static_cast<double>(b);
        report(d.label, "runs: native and uniform budgets", a, b);
      });
      std::vector<double> ep_wall;
      for (auto& j : jobs) {
        if (!j.done) continue;
        if (j.rec.planner == "EP" && j.rec.mode == "native") ep_wall.push_back(j.rec.wall_s);
        runs_.push_back(j.rec);
      }
      stop_if_interrupted();
      // Phase 2: equal time (EP's median wall time) and the anytime limits.
      const double t_equal = ep_wall.empty() ? 0.05 : stats::quartiles(ep_wall).median;
      equal_time_[d.label] = t_equal;
      jobs.clear();
      for (const Row& r : rs) {
        if (r.name != "EP")
          for (int k = 0; k < opt_.runs; ++k)
            jobs.push_back(make_job(r.native.get(), cost, timed(t_equal), base(r, "equal-time", t_equal, k)));
        const int na = opt_.anytime_runs > 0 ? opt_.anytime_runs : opt_.runs;
        for (double lim : opt_.anytime_s)
          for (int k = 0; k < na; ++k)
            jobs.push_back(make_job(r.native.get(), cost, timed(lim), base(r, "anytime", lim, k)));
      }
      take_resumed(jobs);
      run_jobs(jobs, opt_.threads, *stop_, [&](long a, long b) {
        fraction_ = 0.75 + 0.25 * static_cast<double>(a) / static_cast<double>(b);
        report(d.label, "runs: equal time and anytime", a, b);
      });
      for (auto& j : jobs)
        if (j.done) runs_.push_back(j.rec);
      stop_if_interrupted();
      add_ep_equal_time(d.label, t_equal);
      figures_for(*sc, d.label);
      ++maps_done_;
      fraction_ = 0;
    }
    write_maps_report(defs);
  }

  void figures_for(const Scenario& sc, const std::string& label) {
    const std::string s = slug(label);
    // The waypoints are not kept in the records: run 0 of the shown planners is planned again with its seed
    // (the same path: their limits are generations, evaluations or model time).
    std::vector<MapPath> shown;
    std::vector<ViewPath> viewed;
    for (const auto& name : planner_names_) {
      if (suite_ != "comparison" && name != "ga" && name != "EP") continue;
      const auto rs = select(runs_, label, name, "native");
      if (rs.empty()) continue;
      shown.push_back({name == "ga" && suite_ != "comparison" ? "original (ga)"
                       : name == "EP"                         ? "EP (evolved)"
                                                              : name,
                       path_of_run(sc, name, *rs.front())});
      viewed.push_back({shown.back().label, shown.back().waypoints, rs.front()->eval});
    }
    if (opt_.view) {
      ViewOptions vo;
      vo.title = fmt::format("{} ({} suite): run 0", label, suite_);
      write_view(sc, viewed, vo, (fs::path(folder_) / ("view-" + s + ".html")).string());
      add_file("view-" + s + ".html");
    }
    MapOptions mo;
    mo.title = fmt::format("{}: {}", label,
                           suite_ == "comparison" ? "every planner (run 0)" : "original and evolved planner (run 0)");
    render_map(sc, shown, mo, (fs::path(folder_) / ("paths-" + s + ".svg")).string());
    add_file("paths-" + s + ".svg");
    for (const std::string mode : {"native", "uniform", "equal-time"})
      mode_figures(label, mode, fmt::format("{}: fitness F per planner", label),
                   fmt::format("{}: success rate with its Wilson 95 % interval", label),
                   fmt::format("{} budget, {} runs per planner", mode, opt_.runs));
    std::vector<Curve> sr_curves, f_curves;
    for (const auto& name : planner_names_) {
      Curve a{name, {}, {}}, b{name, {}, {}};
      for (double lim : opt_.anytime_s) {
        const auto rs = select(runs_, label, name, "anytime", lim);
        if (rs.empty()) continue;
        const Summary sm = summarise(rs);
        a.x.push_back(1e3 * lim);
        a.y.push_back(100 * sm.sr.p);
        b.x.push_back(1e3 * lim);
        b.y.push_back(sm.mean_f);
      }
      sr_curves.push_back(a);
      f_curves.push_back(b);
    }
    render_curves(sr_curves, f_curves,
                  {fmt::format("{}: success rate and mean F against the running-time limit", label),
                   fmt::format("{} runs per planner and limit", opt_.anytime_runs > 0 ? opt_.anytime_runs : opt_.runs),
                   "running-time limit (ms, log scale)"},
                  "SR %", "mean F", (fs::path(folder_) / ("anytime-" + s + ".svg")).string());
    add_file("anytime-" + s + ".svg");
  }

  /// box-MAP-MODE.svg (F per planner) and sr-MAP-MODE.svg (SR with its Wilson
  /// interval) of one budget mode, over every planner that ran in it.
  void mode_figures(const std::string& label, const std::string& mode, const std::string& f_title,
                    const std::string& sr_title, const std::string& subtitle) {
    std::vector<BoxSeries> box;
    std::vector<IntervalPoint> srs;
    for (const auto& name : planner_names_) {
      const auto rs = select(runs_, label, name, mode);
      if (rs.empty()) continue;
      const Summary sm = summarise(rs);
      box.push_back({name, sm.fitness});
      srs.push_back({name, sm.sr.p, sm.sr.lo, sm.sr.hi});
    }
    const std::string s = slug(label);
    render_box_plot(box, {f_title, subtitle, "F (lower is better)"},
                    (fs::path(folder_) / ("box-" + s + "-" + mode + ".svg")).string());
    render_intervals(srs, {sr_title, subtitle, "SR"}, (fs::path(folder_) / ("sr-" + s + "-" + mode + ".svg")).string());
    add_file("box-" + s + "-" + mode + ".svg");
    add_file("sr-" + s + "-" + mode + ".svg");
  }

  Path3 path_of_run(const Scenario& sc, const std::string& name, const RunRecord& rec) {
    auto scp = std::make_shared<const Scenario>(sc);
    auto cost = make_cost_model(std::make_shared<const Mission>(scp));
    std::shared_ptr<const PathPlanner> p;
    if (name == "EP") {
      const Evolved& e = evolved_cache().at(sc.name);
      p = ep_row(e).native;
    } else {
      const auto it = std::find_if(rows_.begin(), rows_.end(), [&](const Row& r) { return r.name == name; });
      p = it != rows_.end() ? it->native : make_path_planner(find_planner(name));
    }
    return p->plan(cost, plan_run_seed(rec.seed), {}).waypoints;
  }

  void run_missions() {
    const auto& defs = mission_maps();
    maps_total_ = static_cast<double>(defs.size());
    for (std::size_t si = 0; si < defs.size(); ++si) {
      const ScenarioDef& d = defs[si];
      fraction_ = 0;
      auto sc = load_def(d, opt_);
      auto cost = make_cost_model(std::make_shared<const Mission>(sc));
      labels_.push_back(d.label);
      // Evolved once per map (scenario-specific) on its own mission, and with
      // --evolve-missions K on K-1 random ones besides; then flown on the random missions.
      const Evolved ep = evolve(sc, cost, d.label, false, si);
      // The original, the --planner rows, EP.
      std::vector<Row> rs{registry_row(find_planner("ga"))};
      if (!opt_.planners.empty())
        for (const Row& r : rows_)
          if (r.name != "ga") rs.push_back(r);
      rs.push_back(ep_row(ep));
      planner_names_.clear();
      for (const Row& r : rs) planner_names_.push_back(r.name);
      std::vector<Job> jobs;
      std::vector<std::shared_ptr<const CostModel>> mcosts;
      const auto base = [&](const Row& r, const std::string& mode, double limit, int k) {
        return record(d.label, r, mode, limit, k, si, mcosts[static_cast<std::size_t>(k)]->mission());
      };
      for (int k = 0; k < opt_.runs; ++k) {
        const auto [start, goal] =
            random_start_goal(*sc, derive_seed(opt_.seed, {0x4D495353ULL, si, static_cast<std::uint64_t>(k)}));
        mcosts.push_back(make_cost_model(std::make_shared<const Mission>(sc, start, goal)));
        for (const Row& r : rs)
          jobs.push_back(make_job(r.native.get(), mcosts.back(), PlanBudget{}, base(r, "native", 0, k)));
      }
      take_resumed(jobs);
      run_jobs(jobs, opt_.threads, *stop_, [&](long a, long b) {
        fraction_ = 0.25 + 0.5 * static_cast<double>(a) / static_cast<double>(b);
        report(d.label, "runs: random missions", a, b);
      });
      std::vector<double> ep_wall;
      for (auto& j : jobs) {
        if (!j.done) continue;
        if (j.rec.planner == "EP") ep_wall.push_back(j.rec.wall_s);
        runs_.push_back(j.rec);
      }
      stop_if_interrupted();
      // Equal time (a comparison counts only at equal budgets): every other row
      // on the same missions, given EP's median wall time through the
      // running-time ending criterion; EP's native runs stand in its row, as in run_maps.
      const double t_equal = ep_wall.empty() ? 0.05 : stats::quartiles(ep_wall).median;
      equal_time_[d.label] = t_equal;
      jobs.clear();
      for (const Row& r : rs)
        if (r.name != "EP")
          for (int k = 0; k < opt_.runs; ++k)
            jobs.push_back(make_job(r.native.get(), mcosts[static_cast<std::size_t>(k)], timed(t_equal),
                                    base(r, "equal-time", t_equal, k)));
      take_resumed(jobs);
      run_jobs(jobs, opt_.threads, *stop_, [&](long a, long b) {
        fraction_ = 0.75 + 0.25 * static_cast<double>(a) / static_cast<double>(b);
        report(d.label, "runs: equal time", a, b);
      });
      for (auto& j : jobs)
        if (j.done) runs_.push_back(j.rec);
      stop_if_interrupted();
      add_ep_equal_time(d.label, t_equal);
      for (const std::string mode : {"native", "equal-time"})
        mode_figures(d.label, mode, fmt::format("{}: fitness F over {} random missions", d.label, opt_.runs),
                     fmt::format("{}: success rate over {} random missions, Wilson 95 % interval", d.label, opt_.runs),
                     mode == "native" ? std::string("native budgets")
                                      : fmt::format("equal time: EP's median, {:.1f} ms", 1e3 * t_equal));
      mission_figures(*sc, d.label, rs, mcosts);
      ++maps_done_;
    }
    write_missions_report();
  }

  /// The paper's figure of this experiment ("Starting&ending points"): the
  /// original's and the evolved planner's paths on the first missions of the
  /// map, one map each, mission k in the same colour on both; with --view the
  /// 3-D view of both on the first mission. Each run is planned again with its
  /// seed (the same path: the limits are generations, evaluations or model time).
  void mission_figures(const Scenario& sc, const std::string& label, const std::vector<Row>& rs,
                       const std::vector<std::shared_ptr<const CostModel>>& mcosts) {
    const int shown = std::min(kMissionsShown, static_cast<int>(mcosts.size()));
    const std::string s = slug(label);
    std::vector<ViewPath> viewed;
    for (const Row& r : rs) {
      if (r.name != "ga" && r.name != "EP") continue;
      const std::string who = r.name == "EP" ? "evolved" : "original";
      std::vector<MapPath> paths;
      for (const RunRecord* rec : select(runs_, label, r.name, "native")) {
        if (rec->run >= shown) continue;
        const auto& cost = mcosts[static_cast<std::size_t>(rec->run)];
        const Mission& ms = cost->mission();
        const Path3 w = r.native->plan(cost, plan_run_seed(rec->seed), {}).waypoints;
        paths.push_back({fmt::format("mission {}: ({:.0f}, {:.0f}) to ({:.0f}, {:.0f}), {}", rec->run + 1, ms.start().x,
                                     ms.start().y, ms.goal().x, ms.goal().y, rec->eval.success ? "success" : "failure"),
                         w});
        if (rec->run == 0) viewed.push_back({r.name == "EP" ? "EP (evolved)" : "original (ga)", w, rec->eval});
      }
      MapOptions mo;
      mo.title =
          fmt::format("{}: the {} planner on {} of the {} random missions", label, who, paths.size(), mcosts.size());
      mo.path_ends = true;
      const std::string file = "paths-" + s + "-" + who + ".svg";
      render_map(sc, paths, mo, (fs::path(folder_) / file).string());
      add_file(file);
    }
    if (opt_.view && !viewed.empty()) {
      // The view draws the scenario's start and goal: those of mission 1.
      Scenario one = sc;
      const Mission& ms = mcosts.front()->mission();
      one.start = {ms.start().x, ms.start().y}, one.goal = {ms.goal().x, ms.goal().y};
      one.start_z = std::nullopt, one.goal_z = std::nullopt;
      ViewOptions vo;
      vo.title = fmt::format("{} (missions suite): mission 1", label);
      write_view(one, viewed, vo, (fs::path(folder_) / ("view-" + s + ".html")).string());
      add_file("view-" + s + ".html");
    }
  }

  std::string header(const std::string& title) const {
    std::string h = fmt::format("# {}\n\n", title);
    h += fmt::format("- command: `{}`\n", opt_.command.empty() ? "(library call)" : opt_.command);
    h += fmt::format("- evoprog {}, {}, {}\n", EVOPROG_VERSION, today(), machine_text());
    h += fmt::format(
        "- master seed {}; {} runs per planner, map and budget{}; EP's evolution {:.0f} s per map and budget mode "
        "(cluster 16, model time, {}), threads {}{}\n",
        opt_.seed, opt_.runs,
        suite_ == "missions"
            ? ""
            : fmt::format(", {} per anytime limit", opt_.anytime_runs > 0 ? opt_.anytime_runs : opt_.runs),
        opt_.evolve_budget_s,
        suite_ == "missions" && opt_.evolve_missions > 1
            ? fmt::format("on the map's own mission and {} random ones apart from those flown",
                          opt_.evolve_missions - 1)
            : std::string("on the map's own mission"),
        opt_.threads == 0 ? std::string("all cores") : std::to_string(opt_.threads),
        opt_.quick ? "; **quick run: sizes too small for conclusions**" : "");
    h += fmt::format("- peers built: {}\n", peers_text());
    h += "- every run's seed, budget and result: `runs.csv`; budgets and statistics: docs/bench.md\n\n";
    h += "Our fitness F sums the turning angle over all waypoints (docs/model.md), so its values are several "
         "times the paper's; compare the shape of the result, not the numbers. Times: the paper's in seconds on "
         "its machine (Python), ours in milliseconds of wall time.\n\n";
    return h;
  }

  void write_maps_report(const std::vector<ScenarioDef>& defs) {
    const bool comparison = suite_ == "comparison";
    std::string md =
        header(comparison ? "Comparison: the paper's Table \"Statistical Results of Different Algorithms\""
               : suite_ == "density"
                   ? "Obstacle density: the paper's Table \"Performances Measures Under Changing Obstacles\""
                   : "Topographic relief: the paper's Table \"Performances Measures Under different terrains\"");
    if (!comparison) {
      md += "## The paper's table beside ours (run 0, native budgets)\n\n";
      md +=
          "| map | paper: original constraint | fitness | time s | paper: evolved constraint | fitness | time s | "
          "ours: "
          "original constraint | F | time ms | ours: evolved constraint | F | time ms "
          "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& d : defs) {
        const auto o = select(runs_, d.label, "ga", "native");
        const auto e = select(runs_, d.label, "EP", "native");
        if (o.empty() || e.empty() || !d.paper) continue;
        const PaperPair& p = *d.paper;
        md += fmt::format(
            "| {} | {} | {:.2f} | {:.2f} | {} | {:.2f} | {:.2f} | {} | {:.3f} | {:.1f} | {} | {:.3f} | {:.1f} |\n",
            d.label, p.original_constraint, p.original_fitness, p.original_time, p.evolved_constraint,
            p.evolved_fitness, p.evolved_time, constraint_vector(o[0]->eval.g), o[0]->eval.fitness, 1e3 * o[0]->wall_s,
            constraint_vector(e[0]->eval.g), e[0]->eval.fitness, 1e3 * e[0]->wall_s);
      }
      md += "\n(The paper's columns are the paper's figures; ours were measured in this run.)\n\n";
    } else {
      md += "## The paper's table beside ours (native budgets; SR %)\n\n";
      md +=
          "| planner | paper Case 1 | ours Case 1 | paper Case 2 | ours Case 2 | paper Case 3 | ours Case 3 | paper "
          "Case 4 | "
          "ours Case 4 | paper mean SR | ours mean SR (Cases 1-4) | ours random-1 | ours random-2 | paper mean AF | "
          "ours mean AF | "
          "paper mean AT s | ours mean AT ms "
          "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& name : planner_names_) {
        const PaperComparison* pc = nullptr;
        for (const auto& p : paper_comparison())
          if (p.planner == name) pc = &p;
        std::string row = fmt::format("| {} ", name);
        double mean_sr = 0, mean_af = 0, mean_at = 0;
        int cases = 0;
        for (int c = 0; c < 4; ++c) {
          const Summary s = summarise(select(runs_, defs[c].label, name, "native"));
          row += fmt::format("| {} | {:.0f} ", pc ? fmt::format("{:g}", pc->sr[c]) : "-", 100 * s.sr.p);
          mean_sr += s.sr.p;
          mean_af += s.mean_f;
          mean_at += s.mean_wall;
          ++cases;
        }
        const Summary r1 = summarise(select(runs_, defs[4].label, name, "native"));
        const Summary r2 = summarise(select(runs_, defs[5].label, name, "native"));
        row += fmt::format("| {} | {:.1f} | {:.0f} | {:.0f} | {} | {:.3f} | {} | {:.1f} |\n",
                           pc ? fmt::format("{:g}", pc->mean_sr) : "-", 100 * mean_sr / cases, 100 * r1.sr.p,
                           100 * r2.sr.p, pc ? fmt::format("{:g}", pc->mean_af) : "-", mean_af / cases,
                           pc ? fmt::format("{:g}", pc->mean_at) : "-", 1e3 * mean_at / cases);
        md += row;
      }
      md +=
          "\n(The paper's columns are the paper's figures: its HHPSO is the general planner its EP evolved, ours is "
          "`hhpso` of the registry; its EP is the planner evolved for the case, as ours.)\n\n";
    }
    md += "## Goals (issue 8) on this run\n\n" + goals_text(runs_, labels_, planner_names_) + "\n";
    for (const auto& d : defs) {
      md += fmt::format("## {}\n\n", d.label);
      md += fmt::format(
          "Equal-time limit T = {:.1f} ms (the median wall time of EP's evolved planner in its native runs).\n\n",
          1e3 * equal_time_[d.label]);
      for (const std::string mode : {"native", "uniform", "equal-time"}) {
        md += fmt::format("### {} budget\n\n", mode);
        md += stats_table(runs_, d.label, planner_names_, mode) + "\n";
      }
      md += "### anytime: SR % / mean F at each running-time limit\n\n| planner |";
      for (double lim : opt_.anytime_s) md += fmt::format(" {:g} ms |", 1e3 * lim);
      md += "\n|---|";
      for (std::size_t i = 0; i < opt_.anytime_s.size(); ++i) md += "---|";
      md += "\n";
      for (const auto& name : planner_names_) {
        md += fmt::format("| {} |", name);
        for (double lim : opt_.anytime_s) {
          const Summary s = summarise(select(runs_, d.label, name, "anytime", lim));
          md += fmt::format(" {:.0f} / {:.3f} |", 100 * s.sr.p, s.mean_f);
        }
        md += "\n";
      }
      const std::string s = slug(d.label);
      md += fmt::format(
          "\nFigures: [paths](paths-{0}.svg), [F native](box-{0}-native.svg), [F uniform](box-{0}-uniform.svg), "
          "[F equal time](box-{0}-equal-time.svg), [SR native](sr-{0}-native.svg), [SR uniform](sr-{0}-uniform.svg), "
          "[SR equal time](sr-{0}-equal-time.svg), [anytime](anytime-{0}.svg), "
          "[EP's convergence]({0}-evolved-convergence.svg), [EP's planner]({0}-evolved.json), "
          "[EP's uniform planner]({0}-evolved-uniform.json)\n\n",
          s);
    }
    write_text("report.md", md);
  }

  void write_missions_report() {
    std::string md = header("Missions: the paper's Table \"Average Performances Measures with different missions\"");
    md += "## The paper's table beside ours (means over the random missions; constraint = summed violation)\n\n";
    md +=
        "| map | paper: original constraint | fitness | time s | paper: evolved constraint | fitness | time s | ours: "
        "original "
        "constraint | F | time ms | SR % | ours: evolved constraint | F | time ms | SR % | ours: original at EP's "
        "time: constraint | F | SR % "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& d : mission_maps()) {
      const Summary o = summarise(select(runs_, d.label, "ga", "native"));
      const Summary e = summarise(select(runs_, d.label, "EP", "native"));
      const Summary t = summarise(select(runs_, d.label, "ga", "equal-time"));
      const PaperPair& p = *d.paper;
      md += fmt::format(
          "| {} | {} | {:.2f} | {:.2f} | {} | {:.2f} | {:.2f} | {:.3g} | {:.3f} | {:.1f} | {} | {:.3g} | {:.3f} | "
          "{:.1f} | {} | {:.3g} | {:.3f} | {} |\n",
          d.label, p.original_constraint, p.original_fitness, p.original_time, p.evolved_constraint, p.evolved_fitness,
          p.evolved_time, o.mean_violation, o.mean_f, 1e3 * o.mean_wall, pct(o.sr), e.mean_violation, e.mean_f,
          1e3 * e.mean_wall, pct(e.sr), t.mean_violation, t.mean_f, pct(t.sr));
    }
    md +=
        "\n(The paper's columns are the paper's figures; ours were measured in this run. The evolved planner of each "
        "map was evolved once on the map's own start and goal (and the random missions the header names, if any), "
        "then flown on the random missions. \"At EP's "
        "time\": the original on the same missions, given the median wall time of EP's runs on the map through the "
        "running-time ending criterion.)\n\n";
    for (const auto& d : mission_maps()) {
      md += fmt::format("## {}\n\n### native budgets\n\n", d.label) +
            stats_table(runs_, d.label, planner_names_, "native") + "\n";
      md += fmt::format("### equal time: every other row given EP's median wall time, {:.1f} ms\n\n",
                        1e3 * equal_time_[d.label]) +
            stats_table(runs_, d.label, planner_names_, "equal-time") + "\n";
      md += fmt::format(
          "Figures: F over the missions [native](box-{0}-native.svg) and [at equal time](box-{0}-equal-time.svg), SR "
          "[native](sr-{0}-native.svg) and [at equal time](sr-{0}-equal-time.svg), [the original's paths on missions "
          "1-{1}](paths-{0}-original.svg), [the evolved planner's paths on missions 1-{1}](paths-{0}-evolved.svg){2}"
          "{3}{4}\n\n",
          slug(d.label), std::min(kMissionsShown, opt_.runs),
          opt_.view ? fmt::format(", [3-D view of mission 1](view-{}.html)", slug(d.label)) : "",
          link_if_written("EP's planner", slug(d.label) + "-evolved.json"),
          link_if_written("EP's convergence", slug(d.label) + "-evolved-convergence.svg"));
    }
    write_text("report.md", md);
  }

  /// ", [text](path)" to `file` from this suite's folder: its own, or the
  /// density suite's, whose evolutions `bench all` flies in the missions
  /// suite; "" when neither has it.
  std::string link_if_written(const std::string& text, const std::string& file) const {
    for (const std::string& rel : {file, "../density/" + file})
      if (fs::exists(fs::path(folder_) / rel)) return fmt::format(", [{}]({})", text, rel);
    return "";
  }

  void write_common() { write_text("runs.csv", runs_csv(runs_)); }

  void write_text(const std::string& name, const std::string& text) {
    write_file_atomic((fs::path(folder_) / name).string(), text);
    add_file(name);
  }

  std::string suite_;
  SuiteOptions opt_;
  EvolvedCache& cache_;
  std::vector<Row> rows_;  ///< the --planner rows (every registry planner when none is given), EP aside
  std::string folder_;
  std::chrono::steady_clock::time_point t0_;
  std::vector<RunRecord> runs_;
  std::vector<std::string> files_, labels_, planner_names_;
  std::map<std::string, double> equal_time_;
  double maps_done_ = 0, maps_total_ = 1, fraction_ = 0;
  std::atomic<bool> own_stop_{false};
  std::atomic<bool>* stop_;  ///< SuiteOptions::cancel, or own_stop_ when none is given
  std::exception_ptr progress_error_;
  std::map<std::string, RunRecord> resumed_;  ///< --resume: the runs of the earlier runs.csv, by run_key
};

}  // namespace

namespace {

/// A CSV field's text inside its quotes: each quote doubled.
std::string quoted(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out;
}

}  // namespace

std::string runs_csv(const std::vector<RunRecord>& runs) {
  std::string s =
      "suite,scenario,planner,mode,limit_s,run,seed,start_x,start_y,goal_x,goal_y,fitness,length,altitude,radar,"
      "missile,turning,climb,glide,min_height,no_fly,range,no_fly_segments,success,strict_success,wall_s,model_s,"
      "evaluations,generations,status\n";
  for (const auto& r : runs) {
    const auto& f = r.eval.f;
    const auto& g = r.eval.g;
    s += fmt::format(
        "{},\"{}\",{},{},{:g},{},{},{:g},{:g},{:g},{:g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
        "{:.9g},{:g},{:g},{},{},{},{:.6g},{:.6g},{},{},{}\n",
        r.suite, quoted(r.scenario), r.planner, r.mode, r.limit_s, r.run, r.seed, r.start_x, r.start_y, r.goal_x,
        r.goal_y, r.eval.fitness, f.length, f.altitude, f.radar, f.missile, f.turning, g.climb, g.glide, g.min_height,
        g.no_fly, g.range, r.eval.no_fly_segments, r.eval.success ? 1 : 0, r.strict_success ? 1 : 0, r.wall_s,
        r.model_s, r.evaluations, r.generations, r.status);
  }
  return s;
}

namespace {

/// The fields of one CSV line; a field may be quoted ("..."), "" inside quotes is a quote.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

std::vector<RunRecord> read_runs_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the runs file", path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}: empty, expected the header of runs.csv", path));
  const std::vector<std::string> header = csv_fields(line);
  const std::string header_line = runs_csv({});
  const std::vector<std::string> want = csv_fields(header_line.substr(0, header_line.find('\n')));
  if (header != want) throw InputError(fmt::format("{}: line 1: not the header of a runs.csv of this version", path));
  std::vector<RunRecord> out;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() != want.size())
      throw InputError(fmt::format("{}: line {}: {} fields, expected {}", path, n, f.size(), want.size()));
    std::size_t k = 0;
    // The next field as a T (a double, or a whole number: no sign, no fraction).
    const auto next = [&]<typename T>(T v) {
      const std::string& t = f[k];
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (ec != std::errc() || end != t.data() + t.size() || t.empty())
        throw InputError(fmt::format("{}: line {}: {}: not {}: '{}'", path, n, want[k],
                                     std::is_floating_point_v<T> ? "a number" : "a whole number", t));
      ++k;
      return v;
    };
    const auto num = [&] { return next(0.0); };
    const auto integer = [&] { return next(0ULL); };
    RunRecord r;
    r.suite = f[k++], r.scenario = f[k++], r.planner = f[k++], r.mode = f[k++];
    r.limit_s = num();
    r.run = static_cast<int>(integer());
    r.seed = integer();
    r.start_x = num(), r.start_y = num(), r.goal_x = num(), r.goal_y = num();
    auto& fo = r.eval.f;
    auto& g = r.eval.g;
    r.eval.fitness = num();
    fo.length = num(), fo.altitude = num(), fo.radar = num(), fo.missile = num(), fo.turning = num();
    g.climb = num(), g.glide = num(), g.min_height = num(), g.no_fly = num(), g.range = num();
    r.eval.no_fly_segments = static_cast<int>(integer());
    r.eval.success = integer() != 0;
    r.strict_success = integer() != 0;
    r.wall_s = num(), r.model_s = num();
    r.evaluations = static_cast<long>(integer());
    r.generations = static_cast<int>(integer());
    r.status = f[k++];
    out.push_back(std::move(r));
  }
  return out;
}

Interrupted::Interrupted(std::string folder, std::size_t runs)
    : Error(fmt::format("interrupted: {} completed runs written to {}/runs.csv", runs, folder)),
      folder_(std::move(folder)),
      runs_(runs) {}

std::vector<SuiteResult> run_suites(const std::string& suite, const SuiteOptions& opt) {
  const auto& names = suite_names();
  if (std::find(names.begin(), names.end(), suite) == names.end())
    throw ConfigError(
        fmt::format("bench: unknown suite '{}' (suites: density, terrain, missions, comparison, all)", suite));
  if (opt.runs < 1) throw ConfigError(fmt::format("bench --runs {}: at least one run", opt.runs));
  if (opt.anytime_runs < 0)
    throw ConfigError(fmt::format("bench --anytime-runs {}: must be 0 or more", opt.anytime_runs));
  if (!(opt.evolve_budget_s > 0))
    throw ConfigError(fmt::format("bench --budget {:g} s: must be positive", opt.evolve_budget_s));
  if (opt.threads < 0) throw ConfigError(fmt::format("bench --threads {}: must be 0 (all cores) or more", opt.threads));
  if (opt.evolve_missions < 1)
    throw ConfigError(
        fmt::format("bench --evolve-missions {}: at least 1 (the map's own mission)", opt.evolve_missions));
  if (opt.output_dir.empty()) throw ConfigError("bench: give --output DIR");
  if (opt.resume && !fs::is_directory(opt.output_dir))
    throw InputError(fmt::format("bench --resume: --output {}: no such folder (nothing to resume)", opt.output_dir));
  for (double l : opt.anytime_s)
    if (!(l > 0)) throw ConfigError(fmt::format("bench: anytime limit {:g} s must be positive", l));
  EvolvedCache cache;
  std::vector<SuiteResult> out;
  for (const auto& s : names) {
    if (s == "all" || (suite != "all" && s != suite)) continue;
    out.push_back(SuiteRun(s, opt, cache).run());
  }
  return out;
}

}  // namespace evoprog::bench
