// The second calibration of `evolve --calibrate` (api/evolve.hpp,
// planner/calibration.hpp; docs/speed.md "A second calibration"): once the
// generations end the rates are measured again, and when the machine is
// faster now, the re-scoring and the planner file take the new rates; a
// steady machine keeps the first. The calibrations are given, not measured,
// so that the test decides which machine is faster.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include "evoprog/api/evolve.hpp"
#include "evoprog/planner/calibration.hpp"

namespace evoprog {
namespace {

Calibration measured(double planner_s, ModelRates rates) {
  Calibration c;
  c.planner_s = planner_s;
  c.rates = rates;
  return c;
}

TEST(Recalibration, AFasterMachineIsFivePercentFaster) {
  const Calibration first = measured(0.40, {1.4, 1.5, 1.6});
  EXPECT_TRUE(faster_machine(measured(0.30, {}), first));
  EXPECT_TRUE(faster_machine(measured(0.379, {}), first));
  EXPECT_FALSE(faster_machine(measured(0.381, {}), first));  // within 5 %: the same machine
  EXPECT_FALSE(faster_machine(measured(0.50, {}), first));   // slower now: the first stands
  EXPECT_FALSE(faster_machine(measured(0.0, {}), first));    // nothing measured
}

TEST(Recalibration, TheProgrammersRunsTakeTheNewRates) {
  // The on-board GA ends on its own generations, far inside a run limit of
  // 5 s: the same seeds give the same work, at twice the rates twice the time.
  ProgrammerOptions o = testing::small_evolution(4, 3);
  o.expected_time_s = 1.0;
  auto ev = make_serial_evaluator(testing::default_missions(), o);
  Programmer prog(o, *ev);
  const GenomeScore before = prog.rescore(o.onboard, 2);
  prog.set_model_rates({2, 2, 2});
  EXPECT_EQ(prog.options().model_rates, (ModelRates{2, 2, 2}));
  const GenomeScore after = prog.rescore(o.onboard, 2);
  EXPECT_EQ(after.evaluations, before.evaluations);
  EXPECT_EQ(after.fitness, before.fitness);
  EXPECT_NEAR(after.time_s, 2 * before.time_s, 1e-12 * before.time_s);
}

/// A tiny evolution whose calibrations are `first` and, once the generations end, `again`.
Evolved evolve_calibrated(const Calibration& first, const Calibration& again, int& calls) {
  EvolveRequest req;
  req.missions = build_missions({}, {}, "", 1, 5);
  req.options = testing::small_evolution(4, 5);
  req.options.generations = 1;
  req.options.final_candidates = 2;
  req.options.final_repeats = 1;
  req.options.model_rates = first.rates;
  req.threads = 1;
  req.calibration = first;
  req.recalibrate = [&] {
    ++calls;
    return again;
  };
  EvolveObserver quiet;
  return evolve(req, quiet);
}

TEST(Recalibration, AFasterMachineAtTheEndGivesThePlannerFileItsRates) {
  const ModelRates slow{1.4, 1.5, 1.6}, fast{0.9, 0.8, 1.0};
  int calls = 0;
  const Evolved e = evolve_calibrated(measured(0.40, slow), measured(0.25, fast), calls);
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(e.recalibration.has_value());
  EXPECT_TRUE(e.recalibrated);
  EXPECT_EQ(e.planner.options.model_rates, fast);
}

TEST(Recalibration, ASteadyMachineKeepsTheFirstRates) {
  const ModelRates first{0.9, 0.8, 1.0}, second{0.88, 0.8, 0.97};
  int calls = 0;
  const Evolved e = evolve_calibrated(measured(0.25, first), measured(0.245, second), calls);
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(e.recalibration.has_value());
  EXPECT_FALSE(e.recalibrated);
  EXPECT_EQ(e.planner.options.model_rates, first);
}

}  // namespace
}  // namespace evoprog
