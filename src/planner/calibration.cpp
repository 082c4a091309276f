// The calibrated model (include/evoprog/planner/calibration.hpp).
#include "evoprog/planner/calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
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

namespace {

/// Solves A x = b for a symmetric positive 3 × 3 (or, with k = 2, 2 × 2) A by
/// Gaussian elimination; false when A is singular to working precision.
bool solve(int k, double A[3][3], double b[3], double x[3]) {
  for (int i = 0; i < k; ++i) {
    if (!(A[i][i] > 1e-12 * std::abs(A[0][0]))) return false;
    for (int r = i + 1; r < k; ++r) {
      const double f = A[r][i] / A[i][i];
      for (int c = i; c < k; ++c) A[r][c] -= f * A[i][c];
      b[r] -= f * b[i];
    }
  }
  for (int i = k - 1; i >= 0; --i) {
    double v = b[i];
    for (int c = i + 1; c < k; ++c) v -= A[i][c] * x[c];
    x[i] = v / A[i][i];
  }
  return true;
}

/// The least-squares fit of Σ x_j·a_j / W ≈ 1 over the runs for the first k
/// of the columns a = (E − C, O, C), or with k = 2 and `merged` (E, O).
bool fit(const std::vector<CalibrationRun>& runs, int k, bool merged, double x[3]) {
  double A[3][3] = {}, b[3] = {};
  for (const CalibrationRun& r : runs) {
    if (!(r.wall > 0)) continue;
    const double col[3] = {(merged ? r.evaluations : r.evaluations - r.calls) / r.wall, r.operators / r.wall,
                           r.calls / r.wall};
    for (int i = 0; i < k; ++i) {
      b[i] += col[i];
      for (int j = 0; j < k; ++j) A[i][j] += col[i] * col[j];
    }
  }
  if (!solve(k, A, b, x)) return false;
  for (int i = 0; i < k; ++i)
    if (!(x[i] > 0)) return false;
  return true;
}

/// The least-squares fit of the scales (fit_scales, before its last step).
ModelRates fit_least_squares(const std::vector<CalibrationRun>& runs) {
  double x[3] = {0, 0, 0};
  if (fit(runs, 3, false, x)) return {x[0], x[1], x[2]};
  if (fit(runs, 2, true, x)) return {x[0], x[1]};
  // One scale for all: min Σ (s·M / W − 1)², M = E + O.
  double num = 0, den = 0;
  for (const CalibrationRun& r : runs)
    if (r.wall > 0) {
      const double q = (r.evaluations + r.operators) / r.wall;
      num += q, den += q * q;
    }
  const double one = den > 0 ? num / den : 1.0;
  return {one, one};
}

}  // namespace

ModelRates fit_scales(const std::vector<CalibrationRun>& runs) {
  ModelRates s = fit_least_squares(runs);
  // The least squares of M / W − 1 price the runs short: where the runs
  // spread around the model, their fit takes E[q] / E[q²] (q = M / W at one
  // scale), which is 1 / (1 + CV²) of what makes the typical run's wall time
  // its model time, 4-5 % for a spread of 20 % (docs/speed.md "The
  // calibration's bias"). So the scales are multiplied by the median of W / M
  // over the runs: the fit gives their proportions, the median their level.
  std::vector<double> ratio;
  for (const CalibrationRun& r : runs) {
    const double m = s.model_s(r.evaluations, r.calls, r.operators);
    if (r.wall > 0 && m > 0) ratio.push_back(r.wall / m);
  }
  if (ratio.empty()) return s;
  const auto mid = ratio.begin() + static_cast<std::ptrdiff_t>(ratio.size() / 2);
  std::nth_element(ratio.begin(), mid, ratio.end());
  double level = *mid;
  if (ratio.size() % 2 == 0) level = 0.5 * (level + *std::max_element(ratio.begin(), mid));
  s.evaluation_scale *= level;
  s.operator_scale *= level;
  if (s.call_scale > 0) s.call_scale *= level;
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
  double reference = 0, calls = 0;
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
    calls += problem.reference_call_s();
  }
  c.reference_evaluation_s = reference / static_cast<double>(timed.size());
  c.reference_call_s = calls / static_cast<double>(timed.size());

  // The scales: planner runs of kGenomes fixed random genomes (a draw of
  // their own, not BM_WallVsModel's, which checks the result), each on one
  // of the missions in turn, under the model clock to 10 ms of model time at
  // the reference rates, one untimed run first; then the three scales fitted
  // to their wall times (fit_scales). Random genomes price the work the way the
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
      runs.push_back({w, p.evaluation_model_s(), p.call_model_s(), p.model_work().reference_s()});
      c.planner_s += w;
      c.planner_evaluations += p.evaluations();
      c.planner_operator_s += p.model_work().reference_s();
    }
  }
  c.rates = fit_scales(runs);
  // No part below a tenth of the reference (timer noise on a fast machine).
  c.rates.evaluation_scale = std::max(c.rates.evaluation_scale, 0.1);
  c.rates.operator_scale = std::max(c.rates.operator_scale, 0.1);
  if (c.rates.call_scale > 0) c.rates.call_scale = std::max(c.rates.call_scale, 0.1);
  c.evaluation_s = c.rates.model_s(c.reference_evaluation_s, c.reference_call_s, 0);
  return c;
}

bool faster_machine(const Calibration& again, const Calibration& first) {
  return again.planner_s > 0 && again.planner_s < kRecalibrationFaster * first.planner_s;
}

}  // namespace evoprog
