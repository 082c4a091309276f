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

Calibration calibrate(const std::vector<std::shared_ptr<const CostModel>>& missions) {
  Calibration c;
  std::vector<std::shared_ptr<const CostModel>> timed;
  if (missions.empty()) {
    timed.push_back(
        make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario()))));
  } else {
    // Up to four missions, evenly spaced over the list (a general planner's
    // evolution has many; their proportions of threats and path vary).
    const std::size_t k = std::min<std::size_t>(4, missions.size());
    for (std::size_t i = 0; i < k; ++i) timed.push_back(missions[i * missions.size() / k]);
  }
  const PlannerSpec ga = onboard_ga_spec();
  std::vector<Problem> problems;
  std::vector<std::vector<std::vector<double>>> genes;  // 64 varied heuristic paths per mission
  for (const auto& cost : timed) {
    const Mission& ms = cost->mission();
    problems.emplace_back(cost, control_point_count(ga, ms.length() / ms.unit()), ga.smoother);
    if (c.scenarios.empty() || c.scenarios.back() != ms.scenario().name) c.scenarios.push_back(ms.scenario().name);
    Rng rng(derive_seed(1, {0x43414C49ULL}));
    genes.emplace_back(64);
    for (auto& g : genes.back()) heuristic_individual(problems.back(), rng, g);
  }
  c.waypoints = problems.front().layout().m;
  const PlannerSpec big = [&ga] {
    PlannerSpec b = ga;
    b.individuals = 5;  // 200 individuals
    return b;
  }();
  const EndingOverride ending{EndKind::Generations, 30, 0};

  // Rounds of paired measures: a block of evaluations on each mission, then
  // one run of each planner on the first. This VM's speed moves within a
  // fraction of a second (docs/speed.md "On a CPU without AVX-512"), so each
  // round's operator remainder is taken at that round's evaluation scale, and
  // the scales are medians over the rounds.
  constexpr int kRounds = 9;
  const int block = std::max(128, 512 / static_cast<int>(timed.size()));
  std::vector<double> eval_scales, extra_ga, extra_big;
  std::vector<double> reference(timed.size(), 0.0);
  for (int r = 0; r < kRounds; ++r) {
    double wall = 0, ref = 0, first_scale = 0;
    for (std::size_t i = 0; i < problems.size(); ++i) {
      Problem::Workspace ws;
      Evaluation e;
      const auto t0 = Clock::now();
      for (int k = 0; k < block; ++k)
        problems[i].evaluate(genes[i][static_cast<std::size_t>(k) % genes[i].size()], ws, e);
      const double per = since(t0) / block;
      // The reference time of these evaluations, their path-dependent work included.
      const double rf = problems[i].reference_evaluation_s() + problems[i].reference_work_s(ws.work) / block;
      reference[i] = rf;
      if (i == 0) first_scale = per / rf;
      wall += per, ref += rf;
    }
    eval_scales.push_back(wall / ref);
    // Operator work: the planners' wall time beyond their evaluations, over its reference time.
    for (const PlannerSpec* spec : {&ga, &big}) {
      const auto t0 = Clock::now();
      Planner p(*spec, timed.front(), derive_seed(2, {static_cast<std::uint64_t>(r)}), ClockKind::Wall, ending);
      p.run();
      const double w = since(t0);
      c.planner_s += w;
      c.planner_evaluations += p.evaluations();
      const double operators = p.model_work().reference_s();
      c.planner_operator_s += operators;
      (spec == &ga ? extra_ga : extra_big)
          .push_back((w - p.evaluation_model_s() * first_scale) / std::max(operators, 1e-12));
    }
  }
  c.rates.evaluation_scale = median(eval_scales);
  c.reference_evaluation_s = 0;
  for (double rf : reference) c.reference_evaluation_s += rf / static_cast<double>(reference.size());
  c.evaluation_s = c.rates.evaluation_scale * c.reference_evaluation_s;
  // The dearer of the two planners; the operators cost at least a tenth of
  // the reference (timer noise can make the remainder negative on a fast machine).
  c.rates.operator_scale = std::max(std::max(median(extra_ga), median(extra_big)), 0.1);
  return c;
}

}  // namespace evoprog
