// planner.json: a round trip keeps every field; a broken file is rejected with
// a message naming the file and the field.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "evoprog/core/error.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/planner_file.hpp"

namespace evoprog {
namespace {

namespace fs = std::filesystem;

PlannerFile sample() {
  PlannerFile p;
  p.name = "evolved";
  p.genome = 0x0620850534000000ULL;
  p.onboard = encode(find_planner("ga").spec);
  p.onboard_name = "ga";
  p.evolution = {.fitness = 1.25,
                 .raw_fitness = 0.75,
                 .time_s = 0.004,
                 .success = 0.5,
                 .violation = 0.05,
                 .evaluations = 12345,
                 .runs = 4,
                 .f_ep = 0.8};
  p.rescored = {.fitness = 1.5,
                .raw_fitness = 0.8,
                .time_s = 0.005,
                .success = 0.9,
                .violation = 0.01,
                .evaluations = 55555,
                .runs = 10,
                .f_ep = 0.7};
  p.master_seed = 3;
  p.rescore_seed = 0xFFFFFFFFFFFFFFF0ULL;
  p.scenarios = {{"default", "built-in default"}, {"dense", "preset dense seed 4"}};
  p.missions = 6;
  p.generations = 7;
  p.options.cluster = 6;
  p.options.generations = 7;
  p.options.budget_s = 60;
  p.options.expected_time_s = 0.02;
  p.options.w1 = 0.8;
  p.options.w2 = 0.2;
  p.options.repeats = 1;
  p.options.final_repeats = 5;
  p.options.final_race = 3;
  p.options.final_race_repeats = 50;
  p.options.time = TimeMode::Measured;
  p.options.seed = 3;
  p.options.onboard = p.onboard;
  p.version = "0.1.0";
  return p;
}

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("evoprog-pf-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                   "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void expect_same(const GenomeScore& a, const GenomeScore& b) { testing::expect_same_score(a, b); }

TEST(PlannerFile, RoundTrip) {
  TempDir dir;
  const PlannerFile p = sample();
  const std::string path = (dir.path / "planner.json").string();
  save_planner_file(p, path);
  const PlannerFile q = load_planner_file(path);
  EXPECT_EQ(q.name, p.name);
  EXPECT_EQ(q.genome, p.genome);
  EXPECT_EQ(q.onboard, p.onboard);
  EXPECT_EQ(q.onboard_name, "ga");
  expect_same(q.evolution, p.evolution);
  expect_same(q.rescored, p.rescored);
  EXPECT_EQ(q.master_seed, 3u);
  EXPECT_EQ(q.rescore_seed, p.rescore_seed);
  ASSERT_EQ(q.scenarios.size(), 2u);
  EXPECT_EQ(q.scenarios[1].name, "dense");
  EXPECT_EQ(q.scenarios[1].source, "preset dense seed 4");
  EXPECT_EQ(q.missions, 6);
  EXPECT_EQ(q.generations, 7);
  EXPECT_EQ(q.options.cluster, 6);
  EXPECT_EQ(q.options.budget_s, 60);
  EXPECT_EQ(q.options.expected_time_s, 0.02);
  EXPECT_EQ(q.options.w1, 0.8);
  EXPECT_EQ(q.options.w2, 0.2);
  EXPECT_EQ(q.options.repeats, 1);
  EXPECT_EQ(q.options.final_repeats, 5);
  EXPECT_EQ(q.options.final_race, 3);
  EXPECT_EQ(q.options.final_race_repeats, 50);
  EXPECT_EQ(q.options.time, TimeMode::Measured);
  EXPECT_EQ(q.options.seed, 3u);
  EXPECT_EQ(q.options.onboard, p.onboard);
  EXPECT_EQ(q.options.planner_limit.max_evaluations, p.options.planner_limit.max_evaluations);
  EXPECT_EQ(q.version, "0.1.0");
  // Saved again, the file is the same text.
  EXPECT_EQ(planner_file_to_json(q).dump(), planner_file_to_json(p).dump());
}

TEST(PlannerFile, AFileFromBeforeTheRaceReadsAsNoRace) {
  nlohmann::json j = planner_file_to_json(sample());
  ASSERT_TRUE(j["options"].contains("final_race"));
  j["options"].erase("final_race");
  j["options"].erase("final_race_repeats");
  const PlannerFile q = planner_file_from_json(j, "old.json");
  EXPECT_EQ(q.options.final_race, 0);
  EXPECT_EQ(q.options.final_race_repeats, 0);
}

TEST(PlannerFile, WritesEverySlotByName) {
  const PlannerFile p = sample();
  const nlohmann::json j = planner_file_to_json(p);
  EXPECT_EQ(j["format"], 1);
  EXPECT_EQ(j["kind"], "evoprog-planner");
  EXPECT_EQ(j["genome"], genome_to_string(p.genome));
  EXPECT_EQ(j["genome"].get<std::string>().size(), 64u);
  EXPECT_EQ(j["genome_hex"], "0x0620850534000000");
  EXPECT_EQ(j["time_mode"], "measured");
  const auto& fields = genome_fields();
  ASSERT_EQ(j["slots"].size(), fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i)
    EXPECT_EQ(j["slots"][fields[i].token], genome_value_names(i)[field_value(p.genome, fields[i])]) << fields[i].token;
}

std::string error_of(const nlohmann::json& j, const fs::path& path) {
  {
    std::ofstream out(path);
    out << j.dump();
  }
  try {
    load_planner_file(path.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerFile, ErrorsNameTheFileAndField) {
  TempDir dir;
  const fs::path path = dir.path / "broken.json";
  const std::string f = path.string();
  const nlohmann::json good = planner_file_to_json(sample());
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"format", [](auto& j) { j["format"] = 2; }, "format: 2 is not planner format 1"},
      {"kind", [](auto& j) { j["kind"] = "evoprog-checkpoint"; }, "kind: 'evoprog-checkpoint' is not"},
      {"genome missing", [](auto& j) { j.erase("genome"); }, "genome: missing (required)"},
      {"genome bad", [](auto& j) { j["genome"] = "0xZZ"; }, "genome: "},
      {"hex mismatch", [](auto& j) { j["genome_hex"] = "0x1"; }, "genome_hex: 0x0000000000000001 does not match"},
      {"score type", [](auto& j) { j["scores"]["rescored"]["f_ep"] = "high"; },
       "scores.rescored.f_ep: expected a number, got \"high\""},
      {"score missing", [](auto& j) { j["scores"]["evolution"].erase("runs"); }, "scores.evolution.runs: missing"},
      {"success range", [](auto& j) { j["scores"]["evolution"]["success"] = 1.5; }, "scores.evolution.success: 1.5"},
      {"seed", [](auto& j) { j["seeds"]["master"] = -1; }, "seeds.master: expected a non-negative integer"},
      {"scenario", [](auto& j) { j["scenarios"][1].erase("source"); }, "scenarios[1].source: missing"},
      {"weights", [](auto& j) { j["options"]["w1"] = 0.5; }, "options.w2: W1 = 0.5, W2 = 0.2"},
      {"cluster", [](auto& j) { j["options"]["cluster"] = 1; }, "options.cluster: 1 is below 2"},
      {"time mode", [](auto& j) { j["time_mode"] = "wall"; }, "time_mode: 'wall' is not model or measured"},
      {"onboard", [](auto& j) { j["onboard"] = "ga"; }, "onboard: expected a JSON object"},
  };
  for (const auto& c : cases) {
    nlohmann::json j = good;
    c.edit(j);
    const std::string msg = error_of(j, path);
    EXPECT_NE(msg.find(f + ": "), std::string::npos) << c.what << ": " << msg;
    EXPECT_NE(msg.find(c.message), std::string::npos) << c.what << ": " << msg;
  }
  {
    std::ofstream out(path);
    out << "{\"format\": 1, ";
  }
  try {
    load_planner_file(f);
    ADD_FAILURE() << "truncated file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f + ": not valid JSON"), std::string::npos) << e.what();
  }
  try {
    load_planner_file((dir.path / "none.json").string());
    ADD_FAILURE() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.json: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evoprog
