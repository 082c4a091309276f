// irace over the genome (docs/peers-ompl-irace.md): the parameter file names
// every field once, configurations map to genomes and back, the target
// runner's cost is EP's score of the run. Needs no R.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "evoprog/core/error.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/io.hpp"
#include "evoprog/tuning/irace.hpp"
#include "test_helpers.hpp"

namespace evoprog {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') out.push_back(l);
  return out;
}

TEST(Irace, ParameterFileHasOneParameterPerFieldAndEndParamSplit) {
  const auto lines = lines_of(irace_parameter_file());
  EXPECT_EQ(lines.size(), genome_fields().size() + 1);  // End_param: End_gen and End_time
  const std::string text = irace_parameter_file();
  EXPECT_NE(text.find("\"nCP=\" c (0, 1, 2, 3)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"End_time=\" c (0, 1, 2, 3, 4, 5, 6, 7) | End %in% c(\"1\")"), std::string::npos);
  EXPECT_NE(text.find("\"Case2_param=\" c (0, 1, 2, 3) | Case2 %in% c(\"1\", \"2\", \"3\")"), std::string::npos);
  EXPECT_NE(text.find("\"Mgrt=\" c (0, 1, 2, 3) | nP %in% c(\"1\", \"2\", \"3\")"), std::string::npos);
}

TEST(Irace, ConfigurationOfTheGaMapsBackToItsGenome) {
  const std::uint64_t ga = encode(find_planner("ga").spec);
  const std::string conf = irace_configuration(ga);
  std::istringstream in(conf);
  std::string head, row;
  std::getline(in, head);
  std::getline(in, row);
  std::istringstream hs(head), rs(row);
  std::vector<std::string> args;
  for (std::string n, v; hs >> n && rs >> v;)
    if (v != "NA") args.push_back(n + "=" + v);
  EXPECT_EQ(genome_from_irace(args), ga);
  EXPECT_NE(row.find("NA"), std::string::npos);  // one population: Di, Mgrt, Case2 are inactive
}

TEST(Irace, EveryFieldValueSetsItsBits) {
  const std::uint64_t g = genome_from_irace({"nI=5", "Exploit=6", "End_time=3", "End=1", "PFIH=7"});
  const PlannerSpec s = decode(g);
  EXPECT_EQ(s.individuals, 5);
  EXPECT_EQ(s.exploit, ExploitKind::DeRand1);
  EXPECT_EQ(s.end, EndKind::Time);
  EXPECT_EQ(s.end_param, 3);
  EXPECT_EQ(s.pfih, 7);
  EXPECT_THROW(genome_from_irace({"nI=8"}), ConfigError);
  EXPECT_THROW(genome_from_irace({"Nope=1"}), ConfigError);
  EXPECT_THROW(genome_from_irace({"nI"}), ConfigError);
}

TEST(Irace, EpsRunsAreItsCacheTheRescoringAndTheRace) {
  // irace gets as many planner runs as EP's search used: every run of every
  // genome it scored, the re-scoring of its finalists and their race.
  const std::string file = (std::filesystem::temp_directory_path() / "evoprog-irace-ck-test.json").string();
  std::ofstream(file)
      << R"({"kind": "evoprog-checkpoint", "cache": {"1": {"runs": 10}, "2": {"runs": 4}, "3": {"runs": 2}}})";
  ProgrammerOptions o;
  o.final_candidates = 2, o.final_repeats = 30, o.final_race = 4, o.final_race_repeats = 100;
  EXPECT_EQ(ep_planner_runs(file, o, 1), 16 + 2 * 30 + 2 * 100);  // two finalists, both race
  // Over 30 missions a racer's 100 runs are 4 per mission.
  EXPECT_EQ(ep_planner_runs(file, o, 30), 16 + (2 * 30 + 2 * 4) * 30);
  EXPECT_EQ(ep_planner_runs(file, o, 3), 16 + 3 * (2 * 30 + 2 * 34));  // 100 runs over 3: 34 each
  o.final_race = 0;
  EXPECT_EQ(ep_planner_runs(file, o, 1), 16 + 2 * 30);
  std::remove(file.c_str());
}

TEST(Irace, RunCostIsEpsScoreOfTheRun) {
  ProgrammerOptions opt;
  opt.expected_time_s = 0.002;
  const std::uint64_t ga = encode(find_planner("ga").spec);
  const std::string file = std::string(EVOPROG_SOURCE_DIR) + "/data/cases/p-open-hills.json";
  const double c = irace_run_cost(ga, file, 5, opt);
  auto sc = std::make_shared<const Scenario>(load_scenario(file));
  const auto cost = make_cost_model(std::make_shared<const Mission>(sc));
  const GenomeScore s = score_genome(ga, {cost}, 5, 1, opt);
  EXPECT_DOUBLE_EQ(c, 1.0 / s.f_ep);
}

}  // namespace
}  // namespace evoprog
