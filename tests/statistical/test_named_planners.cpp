// Statistical tier: every named planner's success rate and mean fitness on the
// comparison cases case1..case4 over 30 seeds. Prints the table recorded in
// docs/results.md; asserts only what must hold whatever the tuning: every run
// ends with a finite fitness, and every measured rate is consistent with the
// recorded one by an exact binomial test (rate_check.hpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"
#include "rate_check.hpp"

namespace evoprog {
namespace {

// Success rates (%) recorded in docs/results.md: planner -> case1..case4.
const std::map<std::string, std::array<int, 4>> kRecorded = {
    {"ga", {77, 57, 80, 17}},    {"cipso", {70, 43, 80, 17}},       {"jade", {60, 23, 73, 13}},
    {"cipde", {63, 43, 83, 23}}, {"mwps", {80, 63, 87, 47}},        {"hsgwo", {47, 20, 73, 3}},
    {"hhpso", {90, 80, 90, 63}}, {"hhpso-cases", {83, 63, 87, 40}},
};

TEST(StatisticalNamed, ComparisonCases) {
  const char* cases[] = {"case1", "case2", "case3", "case4"};
  fmt::print("| planner | case | SR % | AF | AT ms |\n|---|---|---|---|---|\n");
  for (const auto& np : named_planners()) {
    if (np.is_peer()) continue;  // peers (pagmo-*) have no PlannerSpec to run here
    for (int c = 0; c < 4; ++c) {
      int ok = 0;
      double fit = 0, time = 0;
      for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        auto sc = std::make_shared<const Scenario>(generate_preset(cases[c], seed));
        auto cost = std::make_shared<const PaperCost>(std::make_shared<const Mission>(sc));
        Planner p(np.spec, cost, derive_seed(seed, {2}), np.clock);
        p.run(np.limit);
        ASSERT_TRUE(std::isfinite(p.best().eval.fitness));
        ok += p.best().eval.success ? 1 : 0;
        fit += p.best().eval.fitness;
        time += p.elapsed_s();
      }
      const int rate = static_cast<int>(std::lround(ok * 100.0 / 30));
      fmt::print("| {} | {} | {} | {:.2f} | {:.1f} |\n", np.name, cases[c], rate, fit / 30, time / 30 * 1e3);
      if (auto it = kRecorded.find(np.name); it != kRecorded.end()) {
        expect_rate_holds(ok, 30, it->second[c], fmt::format("{} on {}", np.name, cases[c]));
      }
    }
  }
}

}  // namespace
}  // namespace evoprog
