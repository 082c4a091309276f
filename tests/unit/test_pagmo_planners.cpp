// The pagmo2 adapter's contract (src/peers/pagmo_planners.cpp, docs/spso.md):
// every pagmo-* planner returns a path from start to goal, keeps to its
// evaluation budget, reports our evaluator's score of the path it returns, and
// gives the same path for the same seed. Compiled only with pagmo2.
#include <gtest/gtest.h>

#include <memory>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/peers/pagmo_planners.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const CostModel> paper_mission() {
  static auto sc = std::make_shared<const Scenario>(default_scenario());
  return make_cost_model(std::make_shared<const Mission>(sc));
}

std::shared_ptr<const CostModel> spso_mission() {
  static auto sc = std::make_shared<const Scenario>(load_scenario(EVOPROG_SOURCE_DIR "/data/spso/scenario-1.json"));
  return make_cost_model(std::make_shared<const Mission>(sc));
}

void check_contract(const std::shared_ptr<const CostModel>& cost, long budget) {
  const std::vector<NamedPlanner> peers = pagmo_planners();
  ASSERT_EQ(peers.size(), 11u);
  for (const NamedPlanner& np : peers) {
    SCOPED_TRACE(np.name);
    EXPECT_EQ(find_planner(np.name).name, np.name);  // in the registry
    ASSERT_TRUE(find_planner(np.name).is_peer());
    PlanBudget b;
    b.extra.max_evaluations = budget;
    const PlanOutcome o = np.peer->plan(cost, 42, b);
    // Start to goal.
    const Mission& ms = cost->mission();
    ASSERT_GE(o.waypoints.size(), 2u);
    EXPECT_EQ(o.waypoints[0].x, ms.start().x);
    EXPECT_EQ(o.waypoints[0].y, ms.start().y);
    EXPECT_EQ(o.waypoints[o.waypoints.size() - 1].x, ms.goal().x);
    EXPECT_EQ(o.waypoints[o.waypoints.size() - 1].y, ms.goal().y);
    EXPECT_EQ(o.control_points[0].x, ms.start().x);
    // The budget: never exceeded, and used (no algorithm stops far earlier).
    EXPECT_LE(o.evaluations, budget);
    EXPECT_GT(o.evaluations, budget / 2);
    // The reported score is our evaluator's on the returned path.
    Evaluation e;
    cost->evaluate(o.control_points, o.waypoints, e);
    EXPECT_EQ(e.fitness, o.eval.fitness);
    EXPECT_EQ(e.g.total(), o.eval.g.total());
    EXPECT_EQ(e.success, o.eval.success);
    // Same seed, same path.
    const PlanOutcome again = np.peer->plan(cost, 42, b);
    EXPECT_EQ(again.waypoints.x, o.waypoints.x);
    EXPECT_EQ(again.waypoints.z, o.waypoints.z);
    EXPECT_EQ(again.evaluations, o.evaluations);
  }
}

TEST(PagmoPlanners, ContractOnThePaperModel) { check_contract(paper_mission(), 600); }

TEST(PagmoPlanners, ContractOnTheSpsoModel) { check_contract(spso_mission(), 600); }

TEST(PagmoPlanners, DefaultBudgetIsTheOnBoardGAs) {
  const PlanOutcome o = find_planner("pagmo-de").peer->plan(paper_mission(), 1, {});
  EXPECT_EQ(o.evaluations, kPagmoDefaultEvaluations);
  EXPECT_EQ(o.status, PlanStatus::Evaluations);
}

}  // namespace
}  // namespace evoprog
