// The hard deadline of a planner run (PlanBudget::deadline_s, `plan --deadline`;
// docs/speed.md): every planner returns a path, and a deadline that never
// comes changes nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "evoprog/api/plan.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const CostModel> default_cost() {
  return make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())));
}

void expect_path(const PlanOutcome& o, const std::string& who) {
  ASSERT_GE(o.waypoints.size(), 2u) << who;
  for (std::size_t i = 0; i < o.waypoints.size(); ++i) {
    const Vec3 p = o.waypoints[i];
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << who;
  }
  EXPECT_FALSE(is_skipped(o.eval)) << who;
  EXPECT_TRUE(std::isfinite(o.eval.fitness)) << who;
  EXPECT_GT(o.evaluations, 0) << who;
}

/// A planner with no bound of its own: 10 populations of 600, 500 generations,
/// greedy repair, antibodies and forbidden clones (minutes without a deadline).
PlannerSpec unbounded_spec() {
  PlannerSpec s;
  s.populations = 3;
  s.individuals = 7;
  s.end_param = 7;
  s.repair = RepairKind::Greedy;
  s.antibody = 2;
  s.forbid_clones = true;
  return s;
}

TEST(Deadline, EveryRegistryPlannerReturnsAPath) {
  const auto cost = default_cost();
  PlanBudget budget;
  budget.deadline_s = 0.002;
  for (const auto& np : named_planners()) {
    const PlanOutcome o = make_path_planner(np)->plan(cost, 7, budget);
    expect_path(o, np.name);
    EXPECT_NE(o.status, PlanStatus::Running) << np.name;
  }
}

TEST(Deadline, StopsAnUnboundedGenomeInsideItsFirstGeneration) {
  const auto cost = default_cost();
  PlanBudget budget;
  budget.deadline_s = 0.005;
  const PlanOutcome o = GenomePlanner("big", unbounded_spec()).plan(cost, 3, budget);
  expect_path(o, "big");
  EXPECT_EQ(o.status, PlanStatus::Deadline);
  // 10 x 600 initial individuals and 500 generations: far more than the deadline allows.
  EXPECT_LT(o.evaluations, 6000L * 501);
  EXPECT_LT(o.generations, 500);
}

TEST(Deadline, ADeadlineThatNeverComesChangesNothing) {
  const auto cost = default_cost();
  for (const char* name : {"ga", "hhpso"}) {
    const auto planner = make_path_planner(find_planner(name));
    PlanBudget far;
    far.deadline_s = 3600;
    const PlanOutcome a = planner->plan(cost, 11, {}), b = planner->plan(cost, 11, far);
    EXPECT_EQ(a.waypoints.size(), b.waypoints.size()) << name;
    for (std::size_t i = 0; i < a.waypoints.size() && i < b.waypoints.size(); ++i) {
      EXPECT_EQ(a.waypoints[i].x, b.waypoints[i].x) << name;
      EXPECT_EQ(a.waypoints[i].z, b.waypoints[i].z) << name;
    }
    EXPECT_EQ(a.evaluations, b.evaluations) << name;
    EXPECT_NE(b.status, PlanStatus::Deadline) << name;
  }
}

TEST(Deadline, ThePlanApiReportsTheDeadline) {
  PlanRequest req;
  req.planner.genome = encode(unbounded_spec());
  req.budget.deadline_s = 0.003;
  const PlanResult r = plan(req);
  EXPECT_EQ(r.status, "deadline");
  EXPECT_GE(r.waypoints.size(), 2u);
}

TEST(Deadline, SkippedIsWorseThanAnyPath) {
  Evaluation e;
  mark_skipped(e);
  EXPECT_TRUE(is_skipped(e));
  EXPECT_FALSE(e.success);
  Evaluation bad;
  bad.g.climb = 1e6;
  bad.fitness = 1e9;
  EXPECT_TRUE(better_path(bad, e));
}

}  // namespace
}  // namespace evoprog
