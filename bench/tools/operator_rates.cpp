// The data behind the per-operator rates of model time (docs/speed.md "The
// operators' work, slot by slot", "The repair's own work"): the on-board GA
// and every variant of it that changes one slot (Exploit, Explore, So, Se,
// Rpar, Anti), run with evaluations made nearly free (a cost model of a few
// operations per waypoint on the polyline "smoother"), so that the wall time
// of a run is its operators' work. One CSV row per variant and control-point
// count: the wall time per individual and generation (the median of the runs,
// the evaluations' measured time taken out), at 40 and 200 individuals, and
// the repair's and the antibody's counted work per individual. scripts/fit-operator-rates.py
// turns them into the table of src/planner/model_rates.cpp and the repair's
// rates in include/evoprog/planner/engine.hpp.
//   build/bin/evoprog_operator_rates [RUNS=7] > operators.csv
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "evoprog/bench/latency.hpp"
#include "evoprog/core/memory.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/named_planner.hpp"
#include "evoprog/scenario/generator.hpp"

namespace {

using namespace evoprog;

/// A cost model that costs almost nothing: F from the heights and the spread
/// across, a climb "violation" for about half of the paths, so that the
/// constraint-handling sorts have feasible and infeasible individuals to sort.
class CheapCost final : public CostModel {
 public:
  explicit CheapCost(std::shared_ptr<const Mission> m) : mission_(std::move(m)) {}
  std::string_view name() const override { return "cheap"; }
  const Mission& mission() const override { return *mission_; }
  std::optional<SmootherKind> required_smoother() const override { return SmootherKind::Polyline; }
  void evaluate(const Path3&, const Path3& w, Evaluation& out) const override {
    double z = 0, y = 0;
    for (std::size_t k = 0; k < w.size(); ++k) z += w.z[k], y += std::abs(w.y[k] - w.y[0]);
    out = Evaluation{};
    out.fitness = 1e-3 * z + 1e-2 * y;
    out.f.altitude = z;
    out.g.climb = std::max(0.0, std::fmod(z, 2.0) - 1.0);
    out.success = out.g.climb == 0;
  }

 private:
  std::shared_ptr<const Mission> mission_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory();  // as the CLI does
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const auto mission = std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario()));
  const auto cost = std::make_shared<const CheapCost>(mission);
  const PlannerSpec ga = onboard_ga_spec();

  struct Variant {
    std::string slot;
    int value;
    PlannerSpec spec;
  };
  // The GA, and the GA with one slot set to each of its other values.
  std::vector<Variant> variants{{"base", 0, ga}};
  const auto vary = [&](const char* slot, int values, auto PlannerSpec::*field) {
    for (int v = 0; v < values; ++v) {
      PlannerSpec s = ga;
      s.*field = static_cast<std::remove_reference_t<decltype(s.*field)>>(v);
      if (!(s == ga)) variants.push_back({slot, v, s});
    }
  };
  vary("Exploit", 9, &PlannerSpec::exploit);  // 8 = JADE, outside the genome
  vary("Explore", 8, &PlannerSpec::explore);
  vary("So", 4, &PlannerSpec::sort);
  vary("Se", 4, &PlannerSpec::selection);
  vary("Rpar", 4, &PlannerSpec::repair);
  vary("Anti", 4, &PlannerSpec::antibody);

  // Every configuration is a variant at a population size and a control-point
  // rule; the runs go round all configurations in turn, so that a change of
  // the machine's speed during the measurement falls on all of them alike.
  std::vector<Variant> configs;
  for (const std::uint8_t size : {3, 5})  // 40 and 200 individuals
    for (const ControlPointRule rule : {ControlPointRule::Per10, ControlPointRule::Per2})
      for (Variant v : variants) {
        v.spec.control_points = rule;
        v.spec.individuals = size;
        configs.push_back(v);
      }
  std::vector<std::vector<double>> per_individual(configs.size()), per_evaluation(configs.size()),
      repair_genes(configs.size()), repair_moves(configs.size()), antibody_pairs(configs.size()),
      pair_genes(configs.size());
  std::vector<int> n(configs.size());
  for (int r = -1; r < runs; ++r)  // r = -1: an untimed first round
    for (std::size_t c = 0; c < configs.size(); ++c) {
      const auto t0 = std::chrono::steady_clock::now();
      Planner p(configs[c].spec, cost, 100 + static_cast<std::uint64_t>(r + 1), ClockKind::Model,
                EndingOverride{EndKind::Generations, 100, 0});
      p.run();
      const double wall = seconds_since(t0);
      n[c] = p.problem().layout().n;
      // What the evaluations cost: timed apart on this run's best genes.
      Problem::Workspace ws;
      Evaluation e;
      const auto t1 = std::chrono::steady_clock::now();
      constexpr int kEvals = 2000;
      for (int i = 0; i < kEvals; ++i) p.problem().evaluate(p.best().genes, ws, e);
      const double eval_s = seconds_since(t1) / kEvals;
      if (r < 0) continue;
      // The rest of the counted work (heuristic individuals, ...) at its reference rates.
      const ModelWork& w = p.model_work();
      // (The repair's and the antibody's own work stay in: their rates are fitted from these rows.)
      const double other = w.reference_s() - w.individuals * w.individual_s - w.repair_s() - w.antibody_s();
      const double individuals = std::max(w.individuals, 1.0);
      per_individual[c].push_back((wall - static_cast<double>(p.evaluations()) * eval_s - other) / individuals);
      per_evaluation[c].push_back(eval_s);
      repair_genes[c].push_back(w.repair.genes / individuals);
      repair_moves[c].push_back(w.repair.moves / individuals);
      antibody_pairs[c].push_back(w.antibody_pairs / individuals);
      pair_genes[c].push_back(w.pair_genes / individuals);
    }
  fmt::print(
      "slot,value,control_points,genes,population,individual_s,evaluation_s,repair_genes,repair_moves,antibody_pairs,"
      "pair_genes,runs\n");
  for (std::size_t c = 0; c < configs.size(); ++c)
    fmt::print("{},{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", configs[c].slot, configs[c].value, n[c],
               3 * n[c], population_size(configs[c].spec), percentile(per_individual[c], 0.5),
               percentile(per_evaluation[c], 0.5), percentile(repair_genes[c], 0.5), percentile(repair_moves[c], 0.5),
               percentile(antibody_pairs[c], 0.5), percentile(pair_genes[c], 0.5), runs);
}
