// runs.csv read back (bench --resume, include/evoprog/bench/suite.hpp): every
// field survives the round trip at the precision written; bad files are
// refused with the file, line and field named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "evoprog/bench/suite.hpp"
#include "evoprog/core/error.hpp"

namespace evoprog::bench {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

RunRecord sample() {
  RunRecord r;
  r.suite = "density";
  r.scenario = "a bit more, \"quoted\"";
  r.planner = "EP";
  r.mode = "anytime";
  r.limit_s = 0.02;
  r.run = 7;
  r.seed = 18446744073709551557ULL;
  r.start_x = 1.5, r.start_y = -2, r.goal_x = 100, r.goal_y = 70.25;
  r.eval.fitness = 1.234567891;
  r.eval.f = {10.5, 0.25, 0.125, 0, 3};
  r.eval.g = {0, 0.05, 0, 1, 2};
  r.eval.no_fly_segments = 3;
  r.eval.success = true;
  r.strict_success = false;
  r.wall_s = 0.0123456, r.model_s = 0.01;
  r.evaluations = 4040;
  r.generations = 100;
  r.status = "generations";
  return r;
}

TEST(BenchRunsCsv, RoundTripsEveryField) {
  const RunRecord a = sample();
  const std::string path = write_temp("evoprog-runs-roundtrip.csv", runs_csv({a, a}));
  const auto back = read_runs_csv(path);
  ASSERT_EQ(back.size(), 2u);
  const RunRecord& b = back[1];
  EXPECT_EQ(b.suite, a.suite);
  EXPECT_EQ(b.scenario, a.scenario);
  EXPECT_EQ(b.planner, a.planner);
  EXPECT_EQ(b.mode, a.mode);
  EXPECT_DOUBLE_EQ(b.limit_s, a.limit_s);
  EXPECT_EQ(b.run, a.run);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_DOUBLE_EQ(b.goal_y, a.goal_y);
  EXPECT_NEAR(b.eval.fitness, a.eval.fitness, 1e-8);
  EXPECT_DOUBLE_EQ(b.eval.f.length, 10.5);
  EXPECT_DOUBLE_EQ(b.eval.f.turning, 3);
  EXPECT_DOUBLE_EQ(b.eval.g.glide, 0.05);
  EXPECT_DOUBLE_EQ(b.eval.g.range, 2);
  EXPECT_EQ(b.eval.no_fly_segments, 3);
  EXPECT_TRUE(b.eval.success);
  EXPECT_FALSE(b.strict_success);
  EXPECT_NEAR(b.wall_s, a.wall_s, 1e-7);
  EXPECT_EQ(b.evaluations, 4040);
  EXPECT_EQ(b.generations, 100);
  EXPECT_EQ(b.status, "generations");
  // Written again, the same text.
  EXPECT_EQ(runs_csv(back), runs_csv({a, a}));
}

void expect_refused(const std::string& text, const std::string& words) {
  const std::string path = write_temp("evoprog-runs-bad.csv", text);
  try {
    read_runs_csv(path);
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(BenchRunsCsv, RefusesWhatItDidNotWrite) {
  const std::string good = runs_csv({sample()});
  const std::string header = good.substr(0, good.find('\n') + 1);
  expect_refused("", "empty");
  expect_refused("a,b,c\n", "line 1: not the header");
  expect_refused(header + "density,x,EP\n", "line 2: 3 fields");
  std::string bad = good;
  bad.replace(bad.find(",4040,"), 6, ",40x0,");
  expect_refused(bad, "line 2: evaluations: not a whole number: '40x0'");
  bad = good;
  bad.replace(bad.find(",4040,"), 6, ",-4040,");
  expect_refused(bad, "line 2: evaluations: not a whole number: '-4040'");
  bad = good;
  bad.replace(bad.find(",10.5,"), 6, ",,");
  expect_refused(bad, "line 2: length: not a number: ''");
  EXPECT_THROW(read_runs_csv("/nonexistent/runs.csv"), InputError);
}

}  // namespace
}  // namespace evoprog::bench
