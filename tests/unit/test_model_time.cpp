// Model time (docs/programmer.md "Time"): an evaluation costs its problem's
// reference time, which counts the smoother and the threats; the operators'
// work is counted in ModelWork; model time is exactly the sum of the two.
#include <gtest/gtest.h>

#include <algorithm>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/path_planner.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/search/problem.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const CostModel> cost_of(Scenario s) {
  return make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(std::move(s))));
}

TEST(ModelTime, AnEvaluationCostsItsSmootherAndCostModel) {
  const auto cost = cost_of(default_scenario());
  const Problem bspline(cost, 60, SmootherKind::BSpline), bezier(cost, 60, SmootherKind::Bezier);
  const Layout& L = bspline.layout();
  EXPECT_DOUBLE_EQ(
      bspline.reference_evaluation_s(),
      2e-9 * L.n + reference_smooth_s(SmootherKind::BSpline, L.n + 2, L.m) + cost->reference_evaluation_s(L.m));
  // The Bezier curve applies a dense m × N matrix: dearer than the B-spline's
  // four terms per waypoint, and more so the more control points.
  EXPECT_GT(bezier.reference_evaluation_s(), 1.5 * bspline.reference_evaluation_s());
  const Problem small_bezier(cost, 10, SmootherKind::Bezier), small_bspline(cost, 10, SmootherKind::BSpline);
  EXPECT_LT(small_bezier.reference_evaluation_s() / small_bspline.reference_evaluation_s(),
            bezier.reference_evaluation_s() / bspline.reference_evaluation_s());
  EXPECT_EQ(reference_smooth_s(SmootherKind::Polyline, 12, 12), 0);
}

TEST(ModelTime, ThreatsCostTime) {
  Scenario open = default_scenario();
  open.radars.clear();
  open.missiles.clear();
  open.no_fly_zones.clear();
  const auto with = cost_of(default_scenario()), without = cost_of(open);
  EXPECT_GT(with->reference_evaluation_s(70), without->reference_evaluation_s(70));
  EXPECT_DOUBLE_EQ(without->reference_evaluation_s(70), 70 * 6.8e-9);
}

TEST(ModelTime, ARunLimitHoldsOnTheRunsClock) {
  // StopCondition::seconds_hold (EP's run limit): a generation that the mean
  // generation so far says would end past the bound is not started. The GA's
  // generations cost about 0.5 ms of model time; without it the run ends at
  // the first generation boundary past the bound, as a running-time criterion.
  const auto cost = cost_of(default_scenario());
  const PlannerSpec ga = find_planner("ga").spec;
  const double limit = 0.004;
  double latest = 0, latest_classic = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Planner p(ga, cost, seed, ClockKind::Model, EndingOverride{EndKind::Generations, 100000, 0});
    p.run({.max_seconds = limit, .seconds_hold = true});
    EXPECT_EQ(p.status(), PlanStatus::Time) << seed;
    EXPECT_LE(p.model_time_s(), limit) << seed;
    latest = std::max(latest, p.model_time_s());
    Planner q(ga, cost, seed, ClockKind::Model, EndingOverride{EndKind::Generations, 100000, 0});
    q.run({.max_seconds = limit});
    EXPECT_GE(q.model_time_s(), limit) << seed;
    latest_classic = std::max(latest_classic, q.model_time_s());
  }
  // Not stopped early either: the latest run ends within 0.5 ms of the bound.
  EXPECT_GT(latest, limit - 0.0005);
  EXPECT_GT(latest_classic, limit);
  // EP's run limit holds; tighter() keeps the flag of the bound it takes.
  EXPECT_TRUE(run_limit(ProgrammerOptions{}).seconds_hold);
  EXPECT_TRUE(tighter({.max_seconds = 0.02, .seconds_hold = true}, {.max_seconds = 0.05}).seconds_hold);
  EXPECT_FALSE(tighter({.max_seconds = 0.02, .seconds_hold = true}, {.max_seconds = 0.01}).seconds_hold);
}

TEST(ModelTime, IsTheEvaluationsAndTheCountedWork) {
  const auto cost = cost_of(default_scenario());
  PlannerSpec spec = find_planner("ga").spec;
  spec.antibody = 2;          // pairwise distances
  spec.forbid_clones = true;  // pairwise comparisons
  spec.injection = 1;         // heuristic individuals every generation
  Planner p(spec, cost, 3, ClockKind::Model, EndingOverride{EndKind::Generations, 4, 0});
  p.run();
  const ModelWork& w = p.model_work();
  const double size = population_size(spec), genes = p.problem().layout().genes();
  EXPECT_DOUBLE_EQ(w.individuals, 4 * size);
  EXPECT_DOUBLE_EQ(w.clone_pairs, 4 * size * (size - 1) / 2);
  EXPECT_DOUBLE_EQ(w.pair_genes, 4 * (size * (size - 1) / 2 + size) * genes);
  EXPECT_GT(w.heuristic_genes, size * genes);  // the initial population and the injections
  EXPECT_DOUBLE_EQ(p.model_time_s(),
                   static_cast<double>(p.evaluations()) * p.problem().reference_evaluation_s() + w.reference_s());
}

}  // namespace
}  // namespace evoprog
