// Statistical tier (ctest -L statistical): the on-board GA's success rate over
// 20 seeds on every preset, tested against the rate measured when it was
// recorded (docs/results.md, with the command) by an exact binomial test
// (rate_check.hpp), so that a regression in the model or the GA shows up here.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"
#include "rate_check.hpp"

namespace evoprog {
namespace {

struct Bound {
  const char* preset;
  int measured_percent;  ///< measured over seeds 1..20 with planner seed derive_seed(seed, {1})
};

// Measured with: ctest --test-dir build -L statistical --output-on-failure (prints the table).
constexpr Bound kBounds[] = {
    {"default", 75}, {"base", 60},     {"high-mountain", 5}, {"canyon", 0}, {"hills", 70},
    {"sparse", 80},  {"moderate", 65}, {"more", 75},         {"dense", 45}, {"case1", 75},
    {"case2", 20},   {"case3", 80},    {"case4", 25},
};

TEST(StatisticalGa, SuccessRatePerPreset) {
  const PlannerSpec spec = find_planner("ga").spec;
  for (const Bound& b : kBounds) {
    int ok = 0;
    double fit = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      auto sc = std::make_shared<const Scenario>(generate_preset(b.preset, seed));
      auto cost = std::make_shared<const PaperCost>(std::make_shared<const Mission>(sc));
      Planner p(spec, cost, derive_seed(seed, {1}));
      p.run();
      ok += p.best().eval.success ? 1 : 0;
      fit += p.best().eval.fitness;
    }
    const int rate = ok * 5;
    fmt::print("| {:<14} | {:>3} % | {:.3f} |\n", b.preset, rate, fit / 20);
    expect_rate_holds(ok, 20, b.measured_percent, b.preset);
  }
}

}  // namespace
}  // namespace evoprog
