// Contract of the OMPL peers (docs/peers-ompl-irace.md): each returns a path
// from start to goal within its budget, scored exactly as our evaluator
// scores the returned path. Compiled only when OMPL is found.
#include <gtest/gtest.h>

#include <memory>

#include "evoprog/api/plan.hpp"
#include "evoprog/peers/ompl_planners.hpp"
#include "evoprog/registry/planners.hpp"
#include "test_helpers.hpp"

namespace evoprog {
namespace {

class OmplContract : public ::testing::TestWithParam<const char*> {};

TEST_P(OmplContract, PathFromStartToGoalWithinBudgetScoredByOurEvaluator) {
  const NamedPlanner& np = find_planner(GetParam());
  ASSERT_TRUE(np.is_peer());
  const auto planner = make_path_planner(np);
  EXPECT_EQ(planner->name(), GetParam());
  const auto cost = testing::default_missions().front();
  const Mission& ms = cost->mission();
  PlanBudget budget;
  budget.ending = EndingOverride{.kind = EndKind::Time, .seconds = 0.05};
  const PlanOutcome o = planner->plan(cost, 7, budget);

  ASSERT_GE(o.control_points.size(), 3u);
  ASSERT_GE(o.waypoints.size(), 2u);
  const std::size_t nc = o.control_points.size() - 1, nw = o.waypoints.size() - 1;
  EXPECT_EQ(o.control_points[0].x, ms.start().x);
  EXPECT_EQ(o.control_points[0].y, ms.start().y);
  EXPECT_EQ(o.control_points[0].z, ms.start().z);
  EXPECT_EQ(o.control_points[nc].x, ms.goal().x);
  EXPECT_EQ(o.control_points[nc].y, ms.goal().y);
  EXPECT_EQ(o.control_points[nc].z, ms.goal().z);
  EXPECT_EQ(o.waypoints[0].x, ms.start().x);
  EXPECT_EQ(o.waypoints[nw].x, ms.goal().x);
  EXPECT_EQ(o.waypoints[nw].y, ms.goal().y);
  // The budget (a contract, not a benchmark: the tolerance covers a loaded machine).
  EXPECT_LE(o.wall_s, 0.05 + 1.0);
  EXPECT_EQ(o.status, PlanStatus::Time);
  EXPECT_GT(o.evaluations, 0);

  Evaluation e;
  cost->evaluate(o.control_points, o.waypoints, e);
  EXPECT_EQ(e.fitness, o.eval.fitness);
  EXPECT_EQ(e.success, o.eval.success);
  EXPECT_EQ(e.g.climb, o.eval.g.climb);
  EXPECT_EQ(e.g.glide, o.eval.g.glide);
  EXPECT_EQ(e.g.min_height, o.eval.g.min_height);
  EXPECT_EQ(e.g.no_fly, o.eval.g.no_fly);
  EXPECT_EQ(e.g.range, o.eval.g.range);
}

TEST_P(OmplContract, IterationBudgetEndsTheRun) {
  const auto planner = make_path_planner(find_planner(GetParam()));
  const auto cost = testing::default_missions().front();
  PlanBudget budget;
  budget.extra.max_generations = 50;
  budget.extra.max_seconds = 5;
  const PlanOutcome o = planner->plan(cost, 3, budget);
  EXPECT_TRUE(o.status == PlanStatus::Generations || o.status == PlanStatus::Time) << to_string(o.status);
}

TEST_P(OmplContract, CancelEndsTheRun) {
  const auto planner = make_path_planner(find_planner(GetParam()));
  const auto cost = testing::default_missions().front();
  PlanBudget budget;
  budget.extra.max_seconds = 5;
  budget.cancel = [] { return true; };
  const PlanOutcome o = planner->plan(cost, 3, budget);
  EXPECT_EQ(o.status, PlanStatus::Cancelled);
  EXPECT_LT(o.wall_s, 5.0);
}

INSTANTIATE_TEST_SUITE_P(Peers, OmplContract,
                         ::testing::Values("ompl-rrtstar", "ompl-informedrrtstar", "ompl-bitstar", "ompl-prmstar",
                                           "ompl-fmt"),
                         [](const auto& p) {
                           std::string s = p.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(OmplPlanners, ListedInTheRegistryAndRunByThePlanApi) {
  for (const char* n : {"ompl-rrtstar", "ompl-informedrrtstar", "ompl-bitstar", "ompl-prmstar", "ompl-fmt"})
    EXPECT_TRUE(find_planner(n).is_peer()) << n;
  PlanRequest req;
  req.planner.name = "ompl-informedrrtstar";
  req.budget.ending = EndingOverride{.kind = EndKind::Time, .seconds = 0.02};
  const PlanResult r = plan(req);
  EXPECT_EQ(r.planner_name, "ompl-informedrrtstar");
  EXPECT_TRUE(r.genome.empty());
  EXPECT_GE(r.waypoints.size(), 10u);
}

}  // namespace
}  // namespace evoprog
