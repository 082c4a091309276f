#pragma once
// Helpers shared by the unit tests.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog::testing {

/// Two genome scores are equal field by field (exactly: results are deterministic).
inline void expect_same_score(const GenomeScore& a, const GenomeScore& b) {
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.raw_fitness, b.raw_fitness);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.violation, b.violation);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.runs, b.runs);
  EXPECT_EQ(a.f_ep, b.f_ep);
}

/// One mission: the built-in default scenario with its own start and goal.
inline std::vector<std::shared_ptr<const CostModel>> default_missions() {
  static auto sc = std::make_shared<const Scenario>(default_scenario());
  return {std::make_shared<const PaperCost>(std::make_shared<const Mission>(sc))};
}

/// A small evolution from the on-board GA: 3 generations, 1 run per genome,
/// runs capped at 5·E_t = 10 ms of model time, a race of 4 runs per racer.
inline ProgrammerOptions small_evolution(int cluster, std::uint64_t seed) {
  ProgrammerOptions o;
  o.cluster = cluster;
  o.generations = 3;
  o.repeats = 1;
  o.final_race_repeats = 4;
  o.expected_time_s = 0.002;
  o.seed = seed;
  o.onboard = encode(find_planner("ga").spec);
  return o;
}

}  // namespace evoprog::testing
