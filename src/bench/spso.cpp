// The SPSO benchmark suite (docs/spso.md): runs, summary, report.md, runs.csv
// and the map of the best paths.
#include "evoprog/bench/spso.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "evoprog/api/plan.hpp"
#include "evoprog/bench/suite.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/spso_cost.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/map.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {
namespace {

// The reference figures of the spec page (../shared/spec/spso-benchmark.md).
constexpr double kSpsoBest = 4686.25, kSpsoMean = 4710.3, kSpsoSd = 25.2, kLowerBound = 4616.65;

std::string machine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return fmt::format("{} ({} hardware threads)", model.empty() ? "unknown CPU" : model,
                     std::thread::hardware_concurrency());
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : "-"; }

}  // namespace

SpsoSummary summarize(const std::string& planner, const std::vector<const PlanResult*>& runs) {
  SpsoSummary s;
  s.planner = planner;
  s.runs = static_cast<int>(runs.size());
  if (runs.empty()) return s;
  s.best = runs[0]->eval.fitness;
  for (const PlanResult* r : runs) {
    s.feasible += r->eval.success ? 1 : 0;
    s.best = std::min(s.best, r->eval.fitness);
    s.mean += r->eval.fitness;
    s.mean_wall_s += r->time_s;
    s.mean_evaluations += static_cast<double>(r->evaluations);
  }
  const double n = static_cast<double>(runs.size());
  s.mean /= n, s.mean_wall_s /= n, s.mean_evaluations /= n;
  double ss = 0;
  for (const PlanResult* r : runs) ss += (r->eval.fitness - s.mean) * (r->eval.fitness - s.mean);
  s.sd = runs.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  return s;
}

SpsoBenchResult run_spso_bench(const SpsoBenchOptions& opt, const std::function<void(const std::string&)>& log) {
  auto say = [&](const std::string& m) {
    if (log) log(m);
  };
  if (opt.runs < 1) throw ConfigError(fmt::format("--runs {}: at least one run per planner", opt.runs));
  if (opt.evaluations < 1) throw ConfigError(fmt::format("evaluations {}: must be positive", opt.evaluations));
  const std::string file = opt.scenario.empty() ? bench::default_data_dir() + "/spso/scenario-1.json" : opt.scenario;
  const auto scenario = std::make_shared<const Scenario>(load_scenario(file));
  if (!scenario->spso)
    throw InputError(
        fmt::format("{}: cost_model: the SPSO bench needs \"cost_model\": {{\"kind\": \"spso\", ...}}", file));
  const auto cost = make_cost_model(std::make_shared<const Mission>(scenario));
  const int threads = std::max(1, opt.threads);

  SpsoBenchResult res;
  // The planners: named ones run to the evaluation budget (their own ending
  // gives way, docs/spso.md); peers run under it.
  struct Entry {
    std::string name;
    ResolvedPlanner planner;
    PlanBudget budget;
  };
  std::vector<Entry> entries;
  PlanBudget equal;
  equal.extra.max_evaluations = opt.evaluations;
  for (const auto& name : opt.planners) {
    PlannerChoice c;
    c.name = name;
    ResolvedPlanner rp = resolve_planner(c);
    const NamedPlanner& np = find_planner(name);
    PlanBudget b = equal;
    if (!np.is_peer()) {
      // The generations the budget buys (so that schedules driven by the
      // run's progress, such as the penalty's, span the whole run).
      const long per_gen = static_cast<long>(population_size(np.spec)) * population_count(np.spec);
      b.ending = EndingOverride{EndKind::Generations,
                                static_cast<int>(std::max(1L, (opt.evaluations - per_gen) / per_gen)), 0};
    }
    entries.push_back({name, rp, b});
  }
  for (const auto& p : named_planners())
    if (p.is_peer() && p.name.rfind("pagmo-", 0) == 0) {
      res.pagmo_built.push_back(p.name);
      if (opt.pagmo && std::find(opt.planners.begin(), opt.planners.end(), p.name) == opt.planners.end()) {
        PlannerChoice c;
        c.name = p.name;
        entries.push_back({p.name, resolve_planner(c), equal});
      }
    }

  // EP's planner, evolved on the scenario with the bench's per-run budget as
  // the run limit of every genome (docs/spso.md).
  if (opt.evolve) {
    ProgrammerOptions po;
    po.seed = derive_seed(opt.seed, {0x53505345ULL});
    po.budget_s = opt.evolve_budget_s;
    po.generations = opt.evolve_generations;
    po.cluster = opt.evolve_cluster;
    po.expected_time_s = opt.expected_time_s;
    po.planner_limit.max_evaluations = opt.evaluations;
    po.onboard = encode(find_planner("ga").spec);
    po.final_candidates = 4;
    po.final_repeats = 4;
    // No race: SPSO's runs take 0.1-0.2 s each (docs/spso.md), 4 x 100 more
    // would cost a minute; its finalists differ in cost, not in success.
    po.final_race = 0;
    const auto t0 = std::chrono::steady_clock::now();
    auto evaluator = threads > 1 ? make_thread_evaluator({cost}, po, threads) : make_serial_evaluator({cost}, po);
    Programmer prog(po, *evaluator);
    prog.run([&](const GenerationRecord& r) {
      say(fmt::format("evolve: generation {} best F_EP {:.3g} F {:.2f} success {:.0f} %", r.generation, r.best_f_ep,
                      r.best_fitness, 100 * r.best_success));
    });
    const auto [best, score] = prog.finalize(po.final_candidates, po.final_repeats);
    res.evolve_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    res.evolve_generations = prog.generation();
    res.evolved_genome = genome_to_hex(best);
    say(fmt::format("evolve: {} after {} generations, {:.1f} s (re-scored F {:.2f})", res.evolved_genome,
                    prog.generation(), res.evolve_wall_s, score.raw_fitness));
    ResolvedPlanner rp;
    rp.name = "ep-evolved";
    rp.genome = genome_to_string(best);
    rp.planner = std::make_shared<const GenomePlanner>("ep-evolved", decode(best), run_limit(po), run_clock(po));
    entries.insert(entries.begin(), Entry{"ep-evolved", rp, equal});
  }

  // Every (planner, seed) job; `threads` workers take them in order.
  const std::size_t jobs = entries.size() * static_cast<std::size_t>(opt.runs);
  res.runs.resize(jobs);
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  auto worker = [&] {
    for (std::size_t k = next++; k < jobs; k = next++) {
      const Entry& e = entries[k / opt.runs];
      const std::uint64_t seed = opt.seed + k % opt.runs;
      res.runs[k] = {e.name, plan(e.planner, cost, scenario->name, seed, e.budget)};
      if (k % opt.runs == static_cast<std::size_t>(opt.runs) - 1) {
        std::lock_guard<std::mutex> lock(mu);
        say(fmt::format("{}: {} runs done", e.name, opt.runs));
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::vector<const PlanResult*> rs;
    for (int r = 0; r < opt.runs; ++r) rs.push_back(&res.runs[i * opt.runs + r].result);
    res.summaries.push_back(summarize(entries[i].name, rs));
  }
  if (opt.output_dir.empty()) return res;

  // runs.csv: every run.
  const auto* spso = dynamic_cast<const SpsoCost*>(cost.get());
  std::ostringstream csv;
  csv << "planner,seed,cost,feasible,j1,j2,j3,j4,violation,evaluations,wall_s,status\n";
  for (const SpsoRun& r : res.runs) {
    const Evaluation& e = r.result.eval;
    csv << fmt::format("{},{},{:.6f},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.6f},{}\n", r.planner, r.result.seed,
                       e.fitness, e.success ? 1 : 0, e.f.length, e.f.radar, e.f.altitude, e.f.turning, e.g.total(),
                       r.result.evaluations, r.result.time_s, r.result.status);
  }
  write_file_atomic(opt.output_dir + "/runs.csv", csv.str());

  // best-paths.svg: the best run of each planner; the SPSO threats drawn as the map's circles.
  Scenario drawn = *scenario;
  if (spso) drawn.radars = spso->settings().threats;
  std::vector<MapPath> paths;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const PlanResult* best = nullptr;
    for (int r = 0; r < opt.runs; ++r) {
      const PlanResult& p = res.runs[i * opt.runs + r].result;
      if (!best || better_path(p.eval, best->eval)) best = &p;
    }
    paths.push_back({fmt::format("{} {:.1f}", entries[i].name, best->eval.fitness), best->waypoints});
  }
  MapOptions mo;
  mo.title = fmt::format("SPSO scenario 1: best path of each planner over {} seeds", opt.runs);
  render_map(drawn, paths, mo, opt.output_dir + "/best-paths.svg");

  // report.md.
  std::ostringstream md;
  md << "# SPSO benchmark, scenario 1\n\n";
  md << fmt::format("- command: `{}`\n", opt.command.empty() ? "(library call)" : opt.command);
  md << fmt::format("- evoprog {}; machine: {}; worker threads: {}\n", EVOPROG_VERSION, machine(), threads);
  md << fmt::format("- scenario: `{}`; cost 5·J1 + J2 + 10·J3 + J4 (docs/spso.md)\n", file);
  md << fmt::format("- budget: {} evaluations per run; seeds {}..{} ({} runs per planner)\n", opt.evaluations, opt.seed,
                    opt.seed + opt.runs - 1, opt.runs);
  if (opt.evolve)
    md << fmt::format(
        "- EP's evolved planner: genome {} evolved on this scenario for {:.1f} s ({} generations, cluster {}, "
        "E_t {} s, budget {} s, master seed derived from {}), run under its evolved limit\n",
        res.evolved_genome, res.evolve_wall_s, res.evolve_generations, opt.evolve_cluster, opt.expected_time_s,
        opt.evolve_budget_s, opt.seed);
  md << fmt::format("- pagmo2 peers in this build: {}\n", res.pagmo_built.empty()
                                                              ? std::string("none (built without pagmo2)")
                                                              : fmt::format("{}", fmt::join(res.pagmo_built, ", ")));
  md << "- times are wall-clock seconds on the machine above, measured under whatever load it had\n\n";
  md << "| planner | runs | feasible | best | mean | sd | mean time (s) | mean evaluations |\n";
  md << "|---|---|---|---|---|---|---|---|\n";
  for (const SpsoSummary& s : res.summaries)
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {:.3f} | {:.0f} |\n", s.planner, s.runs, s.feasible, num(s.best),
                      num(s.mean), num(s.sd), s.mean_wall_s, s.mean_evaluations);
  md << fmt::format(
      "| SPSO (Phung & Ha 2021, Octave; spec page) | 4 | 4 | {:.2f} | {:.2f} | {:.2f} | ~500 | 100500 |\n", kSpsoBest,
      kSpsoMean, kSpsoSd);
  md << fmt::format("\nLower bound of any feasible path: 5 x the 3-D start-goal distance = {:.2f}.\n", kLowerBound);
  md << "Costs of infeasible runs (feasible < runs) are the finite SPSO cost with the infinite threat terms capped "
        "(docs/spso.md).\n\n![best paths](best-paths.svg)\n";
  write_file_atomic(opt.output_dir + "/report.md", md.str());
  return res;
}

}  // namespace evoprog
