// One rank() of a constraint-handling sort (So) on a population of the
// default scenario after a few generations of the on-board GA with that sort:
// feasible and infeasible individuals, the mix the sorts see in a run
// (docs/speed.md "The sorts' ranks").
#include <benchmark/benchmark.h>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/operators/sort.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/named_planner.hpp"
#include "evoprog/scenario/generator.hpp"

namespace {

using namespace evoprog;

/// Arguments: So (0..3), So_param (0..7), #I index (2 = 20, 3 = 40, 5 = 200, 6 = 400 individuals).
void BM_Rank(benchmark::State& state) {
  static const auto cost = std::make_shared<const PaperCost>(
      std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())));
  PlannerSpec spec = onboard_ga_spec();
  spec.sort = static_cast<SortKind>(state.range(0));
  spec.sort_param = static_cast<std::uint8_t>(state.range(1));
  spec.individuals = static_cast<std::uint8_t>(state.range(2));
  Planner p(spec, cost, 1);
  for (int g = 0; g < 5; ++g) p.step();
  const Population pop = p.populations()[0];
  const auto sorter = make_sorter(spec.sort, spec.sort_param);
  RunState st;
  st.generation = 5;
  st.progress = 0.05;
  Ranking r;
  for (auto _ : state) {
    sorter->rank(pop, st, r);
    benchmark::DoNotOptimize(r.order.data());
  }
  state.counters["individuals"] = static_cast<double>(pop.size());
  state.counters["per_individual"] = benchmark::Counter(
      static_cast<double>(pop.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rank)->ArgsProduct({{0, 1, 2, 3}, {0, 3}, {2, 3, 5, 6}})->ArgNames({"So", "param", "I"});

}  // namespace
