// `bench latency`'s counts (bench/latency.hpp): its success, strict success
// and per-constraint failure counts, and its F summaries, are those of the
// same plans made one by one, so a user reading "failed ... glide 12" can
// trust what fails. No time is asserted (docs/speed.md: speed goals live in
// the bench target).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <vector>

#include "evoprog/api/plan.hpp"
#include "evoprog/bench/latency.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {
namespace {

TEST(Latency, CountsWhatTheRunsFailOn) {
  // Case 4, where the on-board GA fails on most seeds, so every count is exercised.
  const auto scenario = std::make_shared<const Scenario>(generate_preset("case4", 1));
  const auto cost = make_cost_model(std::make_shared<const Mission>(scenario));
  const ResolvedPlanner ga = resolve_planner(PlannerChoice{});
  LatencyOptions opt;
  opt.runs = 16;
  opt.first_seed = 40;
  const LatencyReport r = measure_latency(ga, cost, opt);

  int successes = 0, strict = 0, failures = 0;
  std::array<int, 5> by{};
  std::vector<double> fitness;
  double success_fitness = 0;
  for (int i = 0; i < opt.runs; ++i) {
    const PlanResult p = plan(ga, cost, scenario->name, opt.first_seed + static_cast<std::uint64_t>(i), opt.budget);
    successes += p.eval.success ? 1 : 0;
    strict += p.eval.success && p.eval.no_fly_segments == 0 ? 1 : 0;
    fitness.push_back(p.eval.fitness);
    if (p.eval.success) success_fitness += p.eval.fitness;
    if (p.eval.success) continue;
    ++failures;
    const auto g = p.eval.g.as_array();
    for (std::size_t k = 0; k < g.size(); ++k) by[k] += Constraints::is_violated(g[k]) ? 1 : 0;
    // A failure violates something, or the success rule would have passed it.
    EXPECT_GE(p.eval.g.violated(), 1);
  }
  ASSERT_EQ(r.runs, opt.runs);
  EXPECT_GT(failures, 0) << "the GA should fail on some seeds of case4";
  EXPECT_EQ(r.failures, failures);
  EXPECT_DOUBLE_EQ(r.success_rate, successes / 16.0);
  EXPECT_DOUBLE_EQ(r.strict_success_rate, strict / 16.0);
  EXPECT_LE(r.strict_success_rate, r.success_rate);
  EXPECT_EQ(r.failed_by, by);
  // F: the same paths' fitness, run by run, and its summaries.
  EXPECT_EQ(r.fitness, fitness);
  double sum = 0;
  for (double f : fitness) sum += f;
  EXPECT_DOUBLE_EQ(r.fitness_mean, sum / 16.0);
  std::vector<double> sorted = fitness;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_DOUBLE_EQ(r.fitness_median, sorted[7]);  // the nearest rank of 0.5 among 16
  ASSERT_GT(successes, 0) << "the GA should succeed on some seeds of case4";
  EXPECT_DOUBLE_EQ(r.success_fitness_mean, success_fitness / successes);
  int counted = 0;
  for (int n : r.failed_by) counted += n;
  EXPECT_GE(counted, r.failures);  // each failed run counts under at least one constraint
}

}  // namespace
}  // namespace evoprog
