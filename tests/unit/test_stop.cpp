// Stop rules that compose (planner/stop.hpp; issue 9): the leaves, any-of and
// all-of with the status they name, a caller's test, and every planner of the
// registry ending where its rule says.
#include <gtest/gtest.h>

#include <limits>

#include "evoprog/core/error.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/stop.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"
#include "test_helpers.hpp"

namespace evoprog {
namespace {

RunProgress at(int generation, long evaluations = 0, double seconds = 0,
               double fitness = std::numeric_limits<double>::infinity(), bool success = false) {
  return {generation, evaluations, seconds, fitness, success};
}

TEST(StopRule, EmptyNeverHolds) {
  EXPECT_TRUE(StopRule().empty());
  EXPECT_FALSE(StopRule().check(at(1000000, 1000000000, 1e9, -1e9, true)));
  EXPECT_TRUE(StopRule::from(StopCondition{}).empty());
  EXPECT_TRUE(StopRule::any_of({}).empty());
  EXPECT_TRUE(StopRule::all_of({StopRule(), StopRule()}).empty());
}

TEST(StopRule, LeavesNameTheirStatus) {
  EXPECT_FALSE(StopRule::generations(5).check(at(4)));
  EXPECT_EQ(StopRule::generations(5).check(at(5)), PlanStatus::Generations);
  EXPECT_FALSE(StopRule::evaluations(100).check(at(0, 99)));
  EXPECT_EQ(StopRule::evaluations(100).check(at(0, 100)), PlanStatus::Evaluations);
  EXPECT_FALSE(StopRule::seconds(0.5).check(at(0, 0, 0.49)));
  EXPECT_EQ(StopRule::seconds(0.5).check(at(0, 0, 0.5)), PlanStatus::Time);
  EXPECT_FALSE(StopRule::fitness_at_most(2.0).check(at(0, 0, 0, 2.01)));
  EXPECT_EQ(StopRule::fitness_at_most(2.0).check(at(0, 0, 0, 2.0)), PlanStatus::Target);
  EXPECT_FALSE(StopRule::success().check(at(0, 0, 0, 1.0, false)));
  EXPECT_EQ(StopRule::success().check(at(0, 0, 0, 1.0, true)), PlanStatus::Target);
  EXPECT_EQ(StopRule::when([](const RunProgress& p) { return p.generation == 3; }).check(at(3)), PlanStatus::Stopped);
  EXPECT_FALSE(StopRule::when([](const RunProgress& p) { return p.generation == 3; }).check(at(2)));
}

TEST(StopRule, AnyOfAndAllOfCompose) {
  const StopRule any = StopRule::generations(10) || StopRule::evaluations(500);
  EXPECT_FALSE(any.check(at(9, 499)));
  EXPECT_EQ(any.check(at(10, 0)), PlanStatus::Generations);
  EXPECT_EQ(any.check(at(0, 500)), PlanStatus::Evaluations);
  EXPECT_EQ(any.check(at(10, 500)), PlanStatus::Generations);  // the first that holds

  // "at least 20 generations, and then a successful path or F <= 1.5"
  const StopRule all = StopRule::generations(20) && (StopRule::success() || StopRule::fitness_at_most(1.5));
  EXPECT_FALSE(all.check(at(19, 0, 0, 1.0, true)));
  EXPECT_FALSE(all.check(at(25, 0, 0, 2.0, false)));
  EXPECT_EQ(all.check(at(25, 0, 0, 2.0, true)), PlanStatus::Target);  // the last of all_of names it

  const StopRule from = StopRule::from(StopCondition{.max_generations = 0, .max_evaluations = 300, .max_seconds = 2});
  EXPECT_FALSE(from.check(at(1000, 299, 1.9)));
  EXPECT_EQ(from.check(at(0, 300, 0)), PlanStatus::Evaluations);
  EXPECT_EQ(from.check(at(0, 0, 2)), PlanStatus::Time);
  // An empty side gives the other.
  EXPECT_EQ((StopRule() && StopRule::generations(1)).check(at(1)), PlanStatus::Generations);
}

TEST(StopRule, RefusesLimitsThatNeverMeanAnything) {
  EXPECT_THROW(StopRule::generations(0), ConfigError);
  EXPECT_THROW(StopRule::evaluations(-5), ConfigError);
  EXPECT_THROW(StopRule::seconds(std::numeric_limits<double>::infinity()), ConfigError);
  EXPECT_THROW(StopRule::fitness_at_most(std::numeric_limits<double>::quiet_NaN()), ConfigError);
  EXPECT_THROW(StopRule::when({}), ConfigError);
}

std::shared_ptr<const CostModel> default_cost() { return testing::default_missions()[0]; }

TEST(StopRule, EndsTheGa) {
  const auto cost = default_cost();
  const auto ga = make_path_planner(find_planner("ga"));
  PlanBudget b;
  b.stop = StopRule::generations(7);
  const PlanOutcome o = ga->plan(cost, 1, b);
  EXPECT_EQ(o.status, PlanStatus::Generations);
  EXPECT_EQ(o.generations, 7);

  // A caller's test sees every generation, in order, and ends the run as Stopped.
  std::vector<int> seen;
  b.stop = StopRule::when([&](const RunProgress& p) {
    seen.push_back(p.generation);
    EXPECT_GT(p.evaluations, 0);
    EXPECT_LT(p.best_fitness, std::numeric_limits<double>::infinity());
    return p.generation >= 4;
  });
  const PlanOutcome s = ga->plan(cost, 1, b);
  EXPECT_EQ(s.status, PlanStatus::Stopped);
  EXPECT_EQ(s.generations, 4);
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4}));

  // A target: the same seed's run ends at the first generation whose best
  // path (better_path order: a feasible path first) has F at most the target.
  b.stop = {};
  const PlanOutcome full = ga->plan(cost, 2, b);
  ASSERT_EQ(full.generations, 100);
  int first = -1;
  b.stop = StopRule::when([&](const RunProgress& p) {
    if (first < 0 && p.best_fitness <= full.eval.fitness) first = p.generation;
    return false;
  });
  (void)ga->plan(cost, 2, b);
  ASSERT_GE(first, 0);
  b.stop = StopRule::fitness_at_most(full.eval.fitness);
  const PlanOutcome t = ga->plan(cost, 2, b);
  EXPECT_EQ(t.status, first < 100 ? PlanStatus::Target : PlanStatus::Generations);
  EXPECT_EQ(t.generations, first);
  EXPECT_LE(t.eval.fitness, full.eval.fitness);
}

TEST(StopRule, EndsEveryPlannerOfTheRegistry) {
  const auto cost = default_cost();
  for (const NamedPlanner& p : named_planners()) {
    PlanBudget b;
    b.extra.max_seconds = 5;  // a bound in case the rule were ignored
    long calls = 0;
    b.stop = StopRule::when([&](const RunProgress& r) {
      ++calls;
      return r.evaluations >= 200;
    });
    const PlanOutcome o = make_path_planner(p)->plan(cost, 3, b);
    EXPECT_EQ(o.status, PlanStatus::Stopped) << p.name << " ended by " << to_string(o.status);
    EXPECT_GT(calls, 0) << p.name;
  }
}

}  // namespace
}  // namespace evoprog
