// The hot loop of everything: one evaluation of a path on the paper's benchmark
// mission (start (0,0), goal (100,70), 3 radars, 3 missile sites, 2 no-fly
// zones; n = 14 control points, m = 70 waypoints), and one GA planner run.
#include <benchmark/benchmark.h>

#include <map>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/operators/init.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"

namespace {

using namespace evoprog;

std::shared_ptr<const PaperCost> benchmark_cost() {
  static auto cost = std::make_shared<const PaperCost>(
      std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())));
  return cost;
}

/// A population's worth of heuristic paths, so the branch predictor sees variety.
struct Paths {
  std::vector<Path3> control, waypoints;
  std::vector<std::vector<double>> genes;
};

const Paths& benchmark_paths(SmootherKind kind) {
  static std::map<int, Paths> cache;
  auto [it, fresh] = cache.try_emplace(static_cast<int>(kind));
  if (fresh) {
    Problem pb(benchmark_cost(), 14, kind);
    Rng rng(7);
    Problem::Workspace ws;
    for (int i = 0; i < 64; ++i) {
      std::vector<double> g;
      heuristic_individual(pb, rng, g);
      Evaluation e;
      pb.evaluate(g, ws, e);
      it->second.control.push_back(ws.control);
      it->second.waypoints.push_back(ws.waypoints);
      it->second.genes.push_back(g);
    }
  }
  return it->second;
}

/// The cost model alone on m = 70 waypoints (issue target: at most 1.5 µs).
void BM_Evaluate(benchmark::State& state) {
  auto cost = benchmark_cost();
  const Paths& p = benchmark_paths(SmootherKind::BSpline);
  Evaluation e;
  std::size_t i = 0;
  double pairs = 0, terms = 0;
  for (auto _ : state) {
    cost->evaluate(p.control[i], p.waypoints[i], e);
    benchmark::DoNotOptimize(e);
    pairs += static_cast<double>(e.work.threat_pairs), terms += static_cast<double>(e.work.radar_terms);
    i = (i + 1) % p.control.size();
  }
  state.counters["waypoints"] = static_cast<double>(p.waypoints[0].size());
  // The path-dependent work per evaluation (Evaluation::work).
  state.counters["threat_pairs"] = benchmark::Counter(pairs, benchmark::Counter::kAvgIterations);
  state.counters["radar_terms"] = benchmark::Counter(terms, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Evaluate);

/// The cost model alone on heuristic B-spline paths of n = 2..112 control
/// points (m = 10..560 waypoints), with the benchmark mission's threats or
/// (second argument 0) without them: the fixed part of an evaluation is the
/// line's intercept over m (docs/speed.md "The calibration fitted to planner runs").
void BM_EvaluateSize(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Scenario sc = default_scenario();
  if (state.range(1) == 0) sc.radars.clear(), sc.missiles.clear(), sc.no_fly_zones.clear();
  const auto cost =
      std::make_shared<const PaperCost>(std::make_shared<const Mission>(std::make_shared<const Scenario>(sc)));
  Problem pb(cost, n, SmootherKind::BSpline);
  Rng rng(7);
  Problem::Workspace ws;
  Evaluation e;
  std::vector<Path3> control, waypoints;
  for (int i = 0; i < 64; ++i) {
    std::vector<double> g;
    heuristic_individual(pb, rng, g);
    pb.evaluate(g, ws, e);
    control.push_back(ws.control);
    waypoints.push_back(ws.waypoints);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    cost->evaluate(control[i], waypoints[i], e);
    benchmark::DoNotOptimize(e);
    i = (i + 1) % control.size();
  }
  state.counters["waypoints"] = static_cast<double>(pb.layout().m);
}
BENCHMARK(BM_EvaluateSize)->ArgsProduct({{2, 4, 8, 14, 28, 56, 112}, {1, 0}})->ArgNames({"n", "threats"});

/// Genes to score: rotate, smooth (each smoother) and evaluate.
void BM_DecodeSmoothEvaluate(benchmark::State& state) {
  const auto kind = static_cast<SmootherKind>(state.range(0));
  Problem pb(benchmark_cost(), 14, kind);
  const Paths& p = benchmark_paths(kind);
  Problem::Workspace ws;
  Evaluation e;
  std::size_t i = 0;
  for (auto _ : state) {
    pb.evaluate(p.genes[i], ws, e);
    benchmark::DoNotOptimize(e);
    i = (i + 1) % p.genes.size();
  }
  state.SetLabel(std::string(to_string(kind)));
}
BENCHMARK(BM_DecodeSmoothEvaluate)->DenseRange(0, 3);

/// The on-board GA: 40 individuals x 100 generations (issue target: under 10 ms).
void BM_GaRun(benchmark::State& state) {
  auto cost = benchmark_cost();
  const PlannerSpec spec = find_planner("ga").spec;
  std::uint64_t seed = 1;
  long evals = 0;
  for (auto _ : state) {
    Planner p(spec, cost, seed++);
    p.run();
    evals = p.evaluations();
    benchmark::DoNotOptimize(p.best().eval.fitness);
  }
  state.counters["evaluations"] = static_cast<double>(evals);
  state.SetLabel("40 x 100");
}
BENCHMARK(BM_GaRun)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

/// The same GA decoded from its 64-bit genome string (issue: a decoded planner
/// adds no cost over the named one; both run the same pipeline).
void BM_GaRunFromGenome(benchmark::State& state) {
  auto cost = benchmark_cost();
  const std::uint64_t g = parse_genome(genome_to_string(encode(find_planner("ga").spec)));
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Planner p(decode(g), cost, seed++);
    p.run();
    benchmark::DoNotOptimize(p.best().eval.fitness);
  }
  state.SetLabel("40 x 100, from genome");
}
BENCHMARK(BM_GaRunFromGenome)->Unit(benchmark::kMillisecond);

/// Every named planner on the benchmark mission with its own budget.
void BM_NamedPlanner(benchmark::State& state) {
  auto cost = benchmark_cost();
  const auto& np = named_planners()[static_cast<std::size_t>(state.range(0))];
  std::uint64_t seed = 1;
  long evals = 0;
  for (auto _ : state) {
    Planner p(np.spec, cost, seed++, np.clock);
    p.run(np.limit);
    evals = p.evaluations();
    benchmark::DoNotOptimize(p.best().eval.fitness);
  }
  state.counters["evaluations"] = static_cast<double>(evals);
  state.SetLabel(np.name);
}
BENCHMARK(BM_NamedPlanner)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

}  // namespace
