// The calibrated model (include/evoprog/planner/calibration.hpp).
#include "evoprog/planner/calibration.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "evoprog/operators/init.hpp"
#include "evoprog/planner/named_planner.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

Calibration calibrate() {
  Calibration c;
  const auto cost =
      make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())));
  const PlannerSpec ga = onboard_ga_spec();
  const Mission& ms = cost->mission();
  const Problem pb(cost, control_point_count(ga, ms.length() / ms.unit()), ga.smoother);
  c.waypoints = pb.layout().m;

  // One evaluation: decode, smooth and score 64 varied heuristic paths, in 7 blocks.
  Rng rng(derive_seed(1, {0x43414C49ULL}));
  std::vector<std::vector<double>> genes(64);
  for (auto& g : genes) heuristic_individual(pb, rng, g);
  Problem::Workspace ws;
  Evaluation e;
  constexpr int kBlock = 2048;
  std::vector<double> blocks;
  for (int b = 0; b < 7; ++b) {
    const auto t0 = Clock::now();
    for (int i = 0; i < kBlock; ++i) pb.evaluate(genes[static_cast<std::size_t>(i) % genes.size()], ws, e);
    blocks.push_back(since(t0) / kBlock);
  }
  c.evaluation_s = median(blocks);
  // The reference time of these evaluations, their path-dependent work included.
  c.reference_evaluation_s = pb.reference_evaluation_s() + pb.reference_work_s(ws.work) / (7.0 * kBlock);
  c.rates.evaluation_scale = c.evaluation_s / c.reference_evaluation_s;

  // Operator work: two planners' wall time beyond their evaluations, over its reference time.
  PlannerSpec big = ga;
  big.individuals = 5;  // 200 individuals
  const EndingOverride ending{EndKind::Generations, 30, 0};
  double scale = 0;
  for (const PlannerSpec& spec : {ga, big}) {
    std::vector<double> extra;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = Clock::now();
      Planner p(spec, cost, derive_seed(2, {static_cast<std::uint64_t>(r)}), ClockKind::Wall, ending);
      p.run();
      const double wall = since(t0);
      c.planner_s += wall;
      c.planner_evaluations += p.evaluations();
      const double reference = p.model_work().reference_s();
      c.planner_operator_s += reference;
      extra.push_back((wall - p.evaluation_model_s() * c.rates.evaluation_scale) / std::max(reference, 1e-12));
    }
    scale = std::max(scale, median(extra));  // the dearer of the two planners
  }
  // The operators cost at least a tenth of the reference (timer noise can
  // make the remainder negative on a fast machine).
  c.rates.operator_scale = std::max(scale, 0.1);
  return c;
}

}  // namespace evoprog
