// The calibrated model (include/evoprog/planner/calibration.hpp).
#include "evoprog/planner/calibration.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "evoprog/operators/init.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/planner/named_planner.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

ModelRates fit_scales(const std::vector<CalibrationRun>& runs) {
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0, one_num = 0, one_den = 0;
  for (const CalibrationRun& r : runs) {
    if (r.wall <= 0) continue;
    const double x = r.evaluations / r.wall, y = r.operators / r.wall;
    a11 += x * x, a12 += x * y, a22 += y * y, b1 += x, b2 += y;
    one_num += x + y, one_den += (x + y) * (x + y);
  }
  const double det = a11 * a22 - a12 * a12;
  ModelRates s{0, 0};
  if (det > 1e-9 * a11 * a22) {
    s.evaluation_scale = (b1 * a22 - b2 * a12) / det;
    s.operator_scale = (a11 * b2 - a12 * b1) / det;
  }
  if (!(s.evaluation_scale > 0 && s.operator_scale > 0)) {
    const double one = one_den > 0 ? one_num / one_den : 1.0;
    s = {one, one};
  }
  return s;
}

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
  // The reference time of one evaluation on the missions timed: the on-board
  // GA's layout, 64 heuristic paths each, their path-dependent work included
  // (what `evolve` prints beside the scales).
  const PlannerSpec ga = onboard_ga_spec();
  double reference = 0;
  for (const auto& cost : timed) {
    const Mission& ms = cost->mission();
    const Problem problem(cost, control_point_count(ga, ms.length() / ms.unit()), ga.smoother);
    if (c.scenarios.empty() || c.scenarios.back() != ms.scenario().name) c.scenarios.push_back(ms.scenario().name);
    if (c.waypoints == 0) c.waypoints = problem.layout().m;
    Rng rng(derive_seed(1, {0x43414C49ULL}));
    Problem::Workspace ws;
    Evaluation e;
    std::vector<double> g;
    constexpr int kPaths = 64;
    for (int k = 0; k < kPaths; ++k) {
      heuristic_individual(problem, rng, g);
      problem.evaluate(g, ws, e);
    }
    reference += problem.reference_evaluation_s() + problem.reference_work_s(ws.work) / kPaths;
  }
  c.reference_evaluation_s = reference / static_cast<double>(timed.size());

  // The scales: planner runs of kGenomes fixed random genomes (a draw of
  // their own, not BM_WallVsModel's, which checks the result), each on one
  // of the missions in turn, under the model clock to 10 ms of model time at
  // the reference rates, one untimed run first; then the two scales fitted to
  // their wall times (fit_scales). Random genomes price the work the way the
  // genomes EP breeds do: every operator slot, population size and smoother
  // (docs/speed.md "The calibration fitted to planner runs": the earlier
  // measure, blocks of evaluations and two GA runs, put the operators at
  // 0.53-0.98 of the reference on a Zen 5 where the evolved planners' runs
  // fit 1.03). Genomes of more than kMaxIndividuals in all are drawn again:
  // they spend the 10 ms in their initial population, and EP does not breed
  // toward them at a run limit of 5·E_t.
  constexpr int kGenomes = 16;
  const EndingOverride ending{EndKind::Time, 0, 0.01};
  std::vector<CalibrationRun> runs;
  constexpr int kMaxIndividuals = 400;
  Rng draw(derive_seed(2, {0x43414C49ULL}));
  for (int g = 0; g < kGenomes; ++g) {
    PlannerSpec spec = decode(draw.next());
    while (population_count(spec) * population_size(spec) > kMaxIndividuals) spec = decode(draw.next());
    const auto& cost = timed[static_cast<std::size_t>(g) % timed.size()];
    for (std::uint64_t r = 0; r < 2; ++r) {
      const auto t0 = Clock::now();
      Planner p(spec, cost, derive_seed(3, {static_cast<std::uint64_t>(g), r}), ClockKind::Model, ending);
      p.run();
      const double w = since(t0);
      if (r == 0) continue;  // the untimed first run
      runs.push_back({w, p.evaluation_model_s(), p.model_work().reference_s()});
      c.planner_s += w;
      c.planner_evaluations += p.evaluations();
      c.planner_operator_s += p.model_work().reference_s();
    }
  }
  c.rates = fit_scales(runs);
  // Neither part below a tenth of the reference (timer noise on a fast machine).
  c.rates.evaluation_scale = std::max(c.rates.evaluation_scale, 0.1);
  c.rates.operator_scale = std::max(c.rates.operator_scale, 0.1);
  c.evaluation_s = c.rates.evaluation_scale * c.reference_evaluation_s;
  return c;
}

}  // namespace evoprog
