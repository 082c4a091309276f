// Scenario files: every broken sample is rejected with a message naming the file and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "evoprog/core/error.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {
namespace {

namespace fs = std::filesystem;
const std::string kData = EVOPROG_DATA_DIR;

std::string error_of(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// scenario_from_json(j, "mem.json") refuses j with a message that contains `message`.
void expect_refused(const nlohmann::json& j, const std::string& message) {
  try {
    scenario_from_json(j, "mem.json", "");
    ADD_FAILURE() << "accepted a scenario that should fail with '" << message << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(ScenarioIo, EveryBrokenSampleNamesFileAndField) {
  const std::vector<std::pair<std::string, std::string>> expect = {
      {"format-2.json", "format: 2 is not a supported format"},
      {"goal-outside.json", "goal: (400, 70) is outside bounds"},
      {"grid-short.json", "terrain.heights: holds"},
      {"missing-bounds.json", "bounds: missing (required)"},
      {"nfz-inverted.json", "no_fly_zones[0].x: min 45 is not below max 30"},
      {"radius-negative.json", "missiles[0].radius: -3 must be positive"},
      {"start-equals-goal.json", "goal: (0, 0) equals the start"},
      {"start-in-nfz.json", "start: (35, 30) is inside no_fly_zones[0]"},
      {"truncated.json", "not valid JSON"},
      {"unknown-kind.json", "terrain.kind: unknown kind \"voxels\""},
      {"weights-bad.json", "weights: [0.5,0.5,0.5,0,0] sums to 1.5, not 1"},
  };
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(kData + "/cases/bad")) {
    const std::string name = entry.path().filename().string();
    const std::string msg = error_of(entry.path().string());
    EXPECT_FALSE(msg.empty()) << name << " was accepted";
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    for (const auto& [file, part] : expect)
      if (file == name) {
        EXPECT_NE(msg.find(part), std::string::npos) << name << ": " << msg;
        ++seen;
      }
  }
  EXPECT_EQ(seen, static_cast<int>(expect.size()));
}

TEST(ScenarioIo, SamplesAndPaperMapsLoad) {
  for (const std::string dir : {"/cases", "/paper"})
    for (const auto& entry : fs::directory_iterator(kData + dir)) {
      if (entry.path().extension() != ".json") continue;
      const Scenario s = load_scenario(entry.path().string());
      EXPECT_FALSE(s.name.empty());
      EXPECT_GE(s.terrain->cols(), 2);
    }
}

TEST(ScenarioIo, MissingFileAndNonFiniteNumbers) {
  EXPECT_THROW(load_scenario("/nonexistent/x.json"), InputError);
  nlohmann::json j = scenario_to_json(default_scenario());
  j["radars"][0]["radius"] = 0;
  try {
    scenario_from_json(j, "mem.json", "");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mem.json: radars[0].radius: 0 must be positive"), std::string::npos)
        << e.what();
  }
  j = scenario_to_json(default_scenario());
  j["bounds"]["x"] = {0, "a"};
  EXPECT_THROW(scenario_from_json(j, "mem.json", ""), InputError);
}

TEST(ScenarioIo, RangeMarginSetsTheMissionRangesDeltaD) {
  // Unset: Δd is a tenth of the start-goal distance; set: the file's value,
  // written back; not positive or not a number: an error naming the field.
  nlohmann::json j = scenario_to_json(default_scenario());
  EXPECT_FALSE(j.contains("range_margin"));
  const auto plain = std::make_shared<const Scenario>(scenario_from_json(j, "mem.json", ""));
  const Mission m0(plain);
  EXPECT_DOUBLE_EQ(m0.margin(), 0.1 * m0.length());
  j["range_margin"] = 25.0;
  const auto wide = std::make_shared<const Scenario>(scenario_from_json(j, "mem.json", ""));
  const Mission m1(wide);
  EXPECT_DOUBLE_EQ(m1.margin(), 25.0);
  EXPECT_LT(m1.y_min(), m0.y_min());
  EXPECT_EQ(scenario_to_json(*wide).at("range_margin"), 25.0);
  for (const nlohmann::json& bad : {nlohmann::json(0), nlohmann::json(-3), nlohmann::json("wide")}) {
    j["range_margin"] = bad;
    expect_refused(j, "mem.json: range_margin");
  }
}

TEST(ScenarioIo, NoFlyRuleIsReadWrittenAndChecked) {
  // Absent: the paper's rule, not written back; "segments": the strict rule,
  // written back; anything else, or with the SPSO cost model: an error naming the field.
  nlohmann::json j = scenario_to_json(default_scenario());
  EXPECT_FALSE(j.contains("no_fly_rule"));
  EXPECT_EQ(scenario_from_json(j, "mem.json", "").no_fly_rule, NoFlyRule::Waypoints);
  j["no_fly_rule"] = "waypoints";
  EXPECT_EQ(scenario_from_json(j, "mem.json", "").no_fly_rule, NoFlyRule::Waypoints);
  j["no_fly_rule"] = "segments";
  const Scenario strict = scenario_from_json(j, "mem.json", "");
  EXPECT_EQ(strict.no_fly_rule, NoFlyRule::Segments);
  EXPECT_EQ(scenario_to_json(strict).at("no_fly_rule"), "segments");
  for (const nlohmann::json& bad : {nlohmann::json("edges"), nlohmann::json(1), nlohmann::json(true)}) {
    j["no_fly_rule"] = bad;
    expect_refused(j, "mem.json: no_fly_rule: unknown rule");
  }
}

TEST(ScenarioIo, WriteReadRoundTripIsAtomic) {
  const fs::path dir = fs::temp_directory_path() / "evoprog-io-test";
  fs::create_directories(dir);
  const Scenario s = default_scenario();
  const std::string path = (dir / "s.json").string();
  save_scenario(s, path);
  const Scenario t = load_scenario(path);
  EXPECT_EQ(t.radars.size(), s.radars.size());
  EXPECT_EQ(t.no_fly_zones, s.no_fly_zones);
  EXPECT_DOUBLE_EQ(t.terrain->height(33.3, 44.4), s.terrain->height(33.3, 44.4));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "s.json");
  EXPECT_THROW(save_scenario(s, (dir / "no-such-dir" / "x.json").string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evoprog
