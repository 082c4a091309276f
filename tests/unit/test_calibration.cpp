// The calibrated model (planner/calibration.hpp; docs/speed.md): calibrate()
// measures positive rates, planner.json records them and reads them back (old
// files without them read as the reference rates), and the planner file's
// planner runs under them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "evoprog/api/plan.hpp"
#include "evoprog/bench/latency.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/planner/calibration.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {
namespace {

PlannerFile calibrated_file() {
  PlannerFile p;
  p.genome = 0x0620850534000000ULL;
  p.onboard = p.genome;
  p.options.model_rates = {1.75, 3.625, 2.5};
  p.version = "test";
  p.missions = 1;
  p.generations = 1;
  p.scenarios = {{"default-1", "built-in default"}};
  return p;
}

TEST(Calibration, TimesTheMissionsItIsGiven) {
  // Without missions the default scenario; with them, up to four of them
  // (their reference times, which depend on the paths and not on the clock,
  // tell which were timed: case1 has twice the default scenario's threats).
  const Calibration d = calibrate();
  ASSERT_EQ(d.scenarios.size(), 1u);
  EXPECT_EQ(d.scenarios[0], default_scenario().name);
  const auto case1 =
      make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(generate_preset("case1", 1))));
  const Calibration c = calibrate({case1});
  EXPECT_EQ(c.scenarios, std::vector<std::string>{"case1-1"});
  EXPECT_GT(c.reference_evaluation_s, d.reference_evaluation_s);
  EXPECT_GT(c.rates.evaluation_scale, 0);
  EXPECT_GE(c.rates.operator_scale, 0.1);
  const Calibration many = calibrate(std::vector<std::shared_ptr<const CostModel>>(9, case1));
  EXPECT_EQ(many.scenarios, std::vector<std::string>{"case1-1"});  // one scenario, timed 4 times
  EXPECT_NEAR(many.reference_evaluation_s, c.reference_evaluation_s, 0.05 * c.reference_evaluation_s);
}

TEST(Calibration, MeasuresPositiveRates) {
  const Calibration c = calibrate();
  EXPECT_GT(c.waypoints, 0);
  EXPECT_GT(c.evaluation_s, 0);
  EXPECT_GT(c.reference_evaluation_s, 0);
  EXPECT_GT(c.rates.evaluation_scale, 0);
  EXPECT_GE(c.rates.operator_scale, 0.1);
  EXPECT_GT(c.rates.call(), 0);
  EXPECT_GT(c.reference_call_s, 0);
  EXPECT_LT(c.reference_call_s, c.reference_evaluation_s);
  EXPECT_DOUBLE_EQ(
      c.rates.evaluation_scale * (c.reference_evaluation_s - c.reference_call_s) + c.rates.call() * c.reference_call_s,
      c.evaluation_s);
  EXPECT_GT(c.planner_evaluations, 0);
  EXPECT_GT(c.planner_operator_s, 0);
}

TEST(Calibration, FitsTheScalesThatExplainTheRuns) {
  // Runs whose wall time is exactly 0.7·(E − C) + 2.5·C + 1.3·O give back
  // 0.7, 2.5 and 1.3 (C of 3-30 % of E, as from small to large paths).
  std::vector<CalibrationRun> runs;
  for (int i = 1; i <= 8; ++i) {
    const double e = 1e-3 * i, c = e * (0.03 + 0.04 * ((i * 5) % 8)), o = 1e-3 * (9 - i) * (i % 3 + 1);
    runs.push_back({0.7 * (e - c) + 2.5 * c + 1.3 * o, e, c, o});
  }
  const ModelRates s = fit_scales(runs);
  EXPECT_NEAR(s.evaluation_scale, 0.7, 1e-9);
  EXPECT_NEAR(s.call_scale, 2.5, 1e-9);
  EXPECT_NEAR(s.operator_scale, 1.3, 1e-9);
  // In relative error: a run ten times longer weighs as much as a short one,
  // so one run 20 % slow moves the fit by a few percent, not to itself.
  runs.push_back({10 * 1.2 * (0.7 * 0.9e-3 + 2.5 * 0.1e-3 + 1.3 * 1e-3), 10e-3, 1e-3, 10e-3});
  const ModelRates t = fit_scales(runs);
  EXPECT_NEAR(t.evaluation_scale, 0.7, 0.1);
  EXPECT_NEAR(t.operator_scale, 1.3, 0.1);
  // Runs whose fixed part is the same share of every evaluation cannot tell
  // it from the rest: two scales, the fixed part at the evaluations'.
  const ModelRates two =
      fit_scales({{0.7 * 1e-3 + 1.3 * 2e-3, 1e-3, 1e-4, 2e-3}, {0.7 * 3e-3 + 1.3 * 1e-3, 3e-3, 3e-4, 1e-3}});
  EXPECT_NEAR(two.evaluation_scale, 0.7, 1e-9);
  EXPECT_NEAR(two.operator_scale, 1.3, 1e-9);
  EXPECT_DOUBLE_EQ(two.call(), two.evaluation_scale);
  EXPECT_EQ(two.call_scale, 0);
  // Runs without operator work cannot tell the evaluations from it: one scale.
  const ModelRates one = fit_scales({{2e-3, 1e-3, 1e-4, 0}, {4e-3, 2e-3, 2e-4, 0}});
  EXPECT_DOUBLE_EQ(one.evaluation_scale, 2.0);
  EXPECT_DOUBLE_EQ(one.operator_scale, 2.0);
  EXPECT_DOUBLE_EQ(one.call(), 2.0);
  EXPECT_EQ(fit_scales({}), ModelRates{});
}

TEST(Calibration, TheTypicalRunTakesItsModelTime) {
  // Runs spread by ±25 % around 0.7·(E − C) + 2.5·C + 1.3·O: the least
  // squares in relative error alone would price them about 3 % short; the
  // fitted scales put the median run's wall time at its model time.
  std::vector<CalibrationRun> runs;
  for (int i = 1; i <= 16; ++i) {
    const double e = 1e-3 * i, c = e * (0.03 + 0.04 * ((i * 5) % 8)), o = 1e-3 * (17 - i) * (i % 3 + 1);
    const double spread = std::exp(0.25 * std::sin(2.1 * i));
    runs.push_back({spread * (0.7 * (e - c) + 2.5 * c + 1.3 * o), e, c, o});
  }
  const ModelRates s = fit_scales(runs);
  std::vector<double> ratio;
  for (const CalibrationRun& r : runs)
    ratio.push_back(r.wall / (s.evaluation_scale * (r.evaluations - r.calls) + s.call() * r.calls +
                              s.operator_scale * r.operators));
  std::sort(ratio.begin(), ratio.end());
  EXPECT_NEAR(0.5 * (ratio[7] + ratio[8]), 1.0, 1e-12);
  EXPECT_GT(ratio.front(), 0.6);
  EXPECT_LT(ratio.back(), 1.6);
}

TEST(Calibration, RecordedInThePlannerFileAndReadBack) {
  const PlannerFile p = calibrated_file();
  const nlohmann::json j = planner_file_to_json(p);
  ASSERT_TRUE(j.at("options").contains("model_rates"));
  const PlannerFile q = planner_file_from_json(j, "test.json");
  EXPECT_EQ(q.options.model_rates, p.options.model_rates);
  EXPECT_DOUBLE_EQ(j["options"]["model_rates"]["call_scale"].get<double>(), 2.5);
  // A file of two scales prices the fixed part at the evaluations' scale: the
  // model time it was evolved under.
  nlohmann::json two = j;
  two["options"]["model_rates"].erase("call_scale");
  const ModelRates tr = planner_file_from_json(two, "two.json").options.model_rates;
  EXPECT_DOUBLE_EQ(tr.call(), tr.evaluation_scale);
  nlohmann::json three = j;
  three["options"]["model_rates"]["call_scale"] = 0;
  EXPECT_THROW(planner_file_from_json(three, "zero.json"), InputError);

  // A file written before the calibration reads as the reference rates.
  nlohmann::json old = j;
  old["options"].erase("model_rates");
  EXPECT_EQ(planner_file_from_json(old, "old.json").options.model_rates, ModelRates{});

  // A file of the earlier model gives seconds per waypoint and per gene
  // against its references of 20 ns and 2 ns: the same scales.
  nlohmann::json legacy = j;
  legacy["options"]["model_rates"] = {{"seconds_per_waypoint", 3.5e-8}, {"seconds_per_gene", 7.25e-9}};
  const ModelRates lr = planner_file_from_json(legacy, "legacy.json").options.model_rates;
  EXPECT_DOUBLE_EQ(lr.evaluation_scale, 1.75);
  EXPECT_DOUBLE_EQ(lr.operator_scale, 3.625);

  nlohmann::json bad = j;
  bad["options"]["model_rates"]["evaluation_scale"] = -1;
  EXPECT_THROW(planner_file_from_json(bad, "bad.json"), InputError);
}

TEST(Calibration, TheRatesFileIsWrittenAndReadBack) {
  // `evoprog calibrate -o FILE` / `evolve --model-rates FILE`.
  const RatesFile f{{0.7, 1.1, 4.2}, {"case1-1"}, "test"};
  const auto path = std::filesystem::temp_directory_path() / "evoprog-rates-test.json";
  save_rates_file(f, path.string());
  const RatesFile g = load_rates_file(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(g.rates, f.rates);
  EXPECT_EQ(g.scenarios, f.scenarios);
  EXPECT_EQ(g.version, "test");

  const nlohmann::json j = rates_file_to_json(f);
  EXPECT_EQ(j.at("format"), "evoprog-model-rates-1");
  nlohmann::json two = j;  // two scales: the fixed part at the evaluations'
  two.erase("call_scale");
  EXPECT_EQ(rates_file_from_json(two, "two.json").rates, (ModelRates{0.7, 1.1}));
  const auto refused = [&](nlohmann::json bad, const char* what) {
    try {
      rates_file_from_json(bad, "bad.json");
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  nlohmann::json bad = j;
  bad["format"] = 1;  // a planner file's format
  refused(bad, "bad.json: format");
  bad = j;
  bad.erase("operator_scale");
  refused(bad, "operator_scale: missing");
  bad = j;
  bad["evaluation_scale"] = "fast";
  refused(bad, "evaluation_scale: expected a number");
  bad = j;
  bad["scenarios"] = "case1-1";
  refused(bad, "scenarios: expected an array");
  refused(nlohmann::json::array(), "expected a JSON object");
  EXPECT_THROW(load_rates_file("/nonexistent/rates.json"), InputError);
}

TEST(Calibration, ThePlannerFileRunsUnderItsRates) {
  const auto path = std::filesystem::temp_directory_path() / "evoprog-calibration-test.json";
  save_planner_file(calibrated_file(), path.string());
  const ResolvedPlanner r = resolve_planner({.planner_file = path.string()});
  std::filesystem::remove(path);
  const auto* gp = dynamic_cast<const GenomePlanner*>(r.planner.get());
  ASSERT_NE(gp, nullptr);
  EXPECT_EQ(gp->rates(), calibrated_file().options.model_rates);
}

TEST(Calibration, ModelTimeFollowsTheRates) {
  const auto cost =
      make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())));
  const PlannerSpec spec = find_planner("ga").spec;
  const EndingOverride ending{EndKind::Generations, 5, 0};
  Planner a(spec, cost, 4, ClockKind::Model, ending), b(spec, cost, 4, ClockKind::Model, ending);
  b.set_model_rates({2, 2});
  a.run();
  b.run();
  EXPECT_EQ(a.best().genes, b.best().genes);
  EXPECT_DOUBLE_EQ(b.model_time_s(), 2 * a.model_time_s());
  // The evaluations' fixed part at a scale of its own; at the evaluations'
  // scale the model time is the two-scale one to the bit.
  Planner c(spec, cost, 4, ClockKind::Model, ending);
  c.set_model_rates({1, 1, 3});
  c.run();
  EXPECT_GT(c.call_model_s(), 0);
  EXPECT_LT(c.call_model_s(), c.evaluation_model_s());
  EXPECT_NEAR(c.model_time_s(), a.model_time_s() + 2 * a.call_model_s(), 1e-12);
  EXPECT_EQ((ModelRates{2, 2}).call(), 2);
}

TEST(Calibration, TheWallModelSweepRunsUnderItsRates) {
  // BM_WallVsModel/calibrated:1 gives the sweep this machine's rates: each
  // genome then runs to the same model time, at four times the rates, in a
  // quarter of the work.
  const auto cost =
      make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(default_scenario())));
  const std::vector<std::pair<std::string, std::shared_ptr<const CostModel>>> maps{{"default", cost}};
  WallModelOptions ref;
  ref.genomes = 2, ref.runs = 1, ref.probe = false;
  WallModelOptions fast = ref;
  fast.rates = {4, 4};
  const auto a = wall_model_sweep(maps, ref), b = wall_model_sweep(maps, fast);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].genome, b[k].genome);
    // Both end at about the sweep's 10 ms of model time (a generation past it at most).
    EXPECT_GT(b[k].model_median_s, 0.5 * ref.model_seconds);
    // A quarter of the work (a generation more or less at the bound).
    EXPECT_LT(b[k].mean_evaluations, 0.4 * a[k].mean_evaluations) << k;
    EXPECT_GT(b[k].mean_evaluations, 0.1 * a[k].mean_evaluations) << k;
  }
}

}  // namespace
}  // namespace evoprog
