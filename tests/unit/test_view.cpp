// Tests of the 3-D view (render_view, write_view, view_mesh; docs/view.md): the
// page holds the scenario's data, no external URL, the mesh bound on a real
// DEM, the sea rule, the safe-height and no-fly marks, the file checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evoprog/core/error.hpp"
#include "evoprog/report/view.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"

namespace fs = std::filesystem;
using namespace evoprog;
using json = nlohmann::json;

namespace {

// The data the page draws: the JSON after "const DATA = " up to the end of its script.
json page_data(const std::string& html) {
  const std::string key = "const DATA = ";
  const auto a = html.find(key);
  if (a == std::string::npos) return {};
  const auto b = html.find(";\n</script>", a);
  if (b == std::string::npos) return {};
  return json::parse(html.substr(a + key.size(), b - a - key.size()));
}

// A straight path from start to goal at `clearance` over the ground, m waypoints.
Path3 straight(const Scenario& s, int m, double clearance) {
  Path3 p;
  for (int k = 0; k < m; ++k) {
    const double t = static_cast<double>(k) / (m - 1);
    const double x = s.start.x + t * (s.goal.x - s.start.x), y = s.start.y + t * (s.goal.y - s.start.y);
    p.push_back({x, y, s.terrain->height(x, y) + clearance});
  }
  return p;
}

// A small scenario on a 5 x 4 grid with one radar, missile site and no-fly zone.
Scenario small_grid(std::vector<double> heights, TerrainSource::Kind kind) {
  Scenario s;
  s.name = "small";
  s.bounds = {0, 40, 0, 30};
  s.terrain = std::make_shared<const Terrain>(0, 0, 10, 5, 4, std::move(heights));
  s.terrain_source.kind = kind;
  s.start = {1, 15};
  s.goal = {39, 15};
  s.radars = {{{10, 10}, 6}};
  s.missiles = {{{30, 20}, 5}};
  s.no_fly_zones = {{18, 22, 5, 25}};
  s.safe_height = 2;
  return s;
}

std::string read_all(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(View, DefaultScenarioPageHoldsItsData) {
  const Scenario s = default_scenario();
  Evaluation e;
  e.fitness = 4.25;
  e.success = true;
  const std::string html =
      render_view(s, {{"first plan", straight(s, 40, 3), e}, {"second plan", straight(s, 60, 1), std::nullopt}}, {});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>" + s.name + "</title>"), std::string::npos);
  EXPECT_NE(html.find("THREE"), std::string::npos);  // three.js is inlined
  const json d = page_data(html);
  ASSERT_TRUE(d.is_object());
  EXPECT_EQ(d["name"], s.name);
  EXPECT_EQ(d["radars"].size(), s.radars.size());
  EXPECT_EQ(d["missiles"].size(), s.missiles.size());
  EXPECT_EQ(d["nofly"].size(), s.no_fly_zones.size());
  EXPECT_DOUBLE_EQ(d["safe_height"].get<double>(), s.safe_height);
  // A radar's range is a sphere about its antenna, the safe height above the ground.
  const Site& r0 = s.radars[0];
  EXPECT_NEAR(d["radars"][0]["z"].get<double>(), s.terrain->height(r0.center.x, r0.center.y) + s.safe_height, 1e-3);
  EXPECT_DOUBLE_EQ(d["radars"][0]["r"].get<double>(), r0.radius);
  ASSERT_EQ(d["paths"].size(), 2u);
  EXPECT_EQ(d["paths"][0]["label"], "first plan");
  EXPECT_EQ(d["paths"][0]["colour"], "#1f4ee0");  // the maps' palette
  EXPECT_EQ(d["paths"][1]["colour"], "#d11fbf");
  EXPECT_DOUBLE_EQ(d["paths"][0]["summary"]["fitness"].get<double>(), 4.25);
  EXPECT_TRUE(d["paths"][0]["summary"]["success"].get<bool>());
  EXPECT_FALSE(d["paths"][1]["summary"].contains("fitness"));
  EXPECT_EQ(d["paths"][1]["x"].size(), 60u);
  // Generated terrain has no sea; its ramp spans its heights as on the maps.
  EXPECT_FALSE(d["terrain"]["sea"].get<bool>());
  EXPECT_DOUBLE_EQ(d["terrain"]["ramp_lo"].get<double>(), s.terrain->min_height());
  const auto nx = d["terrain"]["xs"].size(), ny = d["terrain"]["ys"].size();
  EXPECT_EQ(d["terrain"]["heights_u16"].get<std::string>().size(), (2 * nx * ny + 2) / 3 * 4);  // base64 uint16
  // The steps give the heights back to half a step: the lowest and highest height exactly.
  EXPECT_DOUBLE_EQ(d["terrain"]["q_lo"].get<double>(), s.terrain->min_height());
  EXPECT_NEAR(d["terrain"]["q_lo"].get<double>() + 65535 * d["terrain"]["q_step"].get<double>(),
              d["terrain"]["max"].get<double>(), 1e-9);
  EXPECT_LE(d["terrain"]["triangles"].get<long>(), 500000);
}

TEST(View, NoExternalUrlNorOtherFile) {
  const Scenario s = default_scenario();
  // A label that tries to end the script element stays inside its string.
  const std::string html =
      render_view(s, {{"x</script><script src=\"https://example.org/a.js\">", straight(s, 5, 2)}}, {});
  for (const char* bad : {"http://", "https://", "//cdn", "<script src", "<link", "<img", "<iframe", "@import"})
    EXPECT_EQ(html.find(bad), std::string::npos) << bad;
  EXPECT_EQ(page_data(html)["paths"][0]["label"], "x</script><script src=\"https://example.org/a.js\">");
  EXPECT_EQ(html.find("/*@"), std::string::npos);  // every template slot filled
}

TEST(View, MeshBoundRespectedAndStrideMinimal) {
  const Scenario s = default_scenario();
  for (long bound : {2L, 100L, 5000L, 123457L, 500000L, 10000000L}) {
    const ViewMesh m = view_mesh(s, bound);
    EXPECT_LE(m.triangles, bound) << bound;
    EXPECT_EQ(m.triangles, 2L * (m.columns - 1) * (m.rows - 1));
    if (m.stride > 1) {
      // One step finer would break the bound.
      const long nx = s.terrain->cols() - 1, ny = s.terrain->rows() - 1, k = m.stride - 1;
      EXPECT_GT(2 * ((nx + k - 1) / k) * ((ny + k - 1) / k), bound) << bound;
    }
  }
  EXPECT_EQ(view_mesh(s, 10000000L).stride, 1);
  EXPECT_THROW(view_mesh(s, 1), InputError);
}

TEST(View, ChristmasIslandDecimatedWithFullResolutionClearance) {
  const std::string file = std::string(EVOPROG_SOURCE_DIR) + "/examples/christmas-island.json";
  const Scenario s = load_scenario(file);
  const ViewMesh m = view_mesh(s, 500000);
  EXPECT_GT(m.stride, 1);  // 1045 x 879 points: 1.8 M triangles at full resolution
  EXPECT_LE(m.triangles, 500000);
  const Path3 p = straight(s, 80, 10);  // 10 above the ground, the safe height is 30
  const std::string html = render_view(s, {{"low", p}}, {});
  const json d = page_data(html);
  EXPECT_EQ(d["terrain"]["triangles"].get<long>(), m.triangles);
  EXPECT_EQ(d["terrain"]["stride"].get<int>(), m.stride);
  EXPECT_TRUE(d["terrain"]["sea"].is_boolean());
  // The ground and clearance under the path come from the full-resolution terrain.
  const json& jp = d["paths"][0];
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(jp["ground"][k].get<double>(), s.terrain->height(p.x[k], p.y[k]), 1e-3) << k;
    EXPECT_NEAR(jp["clearance"][k].get<double>(), 10.0, 1e-3) << k;
  }
  // 10 below the safe height over the middle of the path: marked.
  EXPECT_GT(jp["summary"]["unsafe"].get<int>(), 60);
  EXPECT_LE(html.size(), 8u << 20);
}

TEST(View, SalishSeaExampleHasItsCoastline) {
  // A real DEM with sea (data/dem/salish-sea-2431m.asc, depths set to 0).
  const std::string file = std::string(EVOPROG_SOURCE_DIR) + "/examples/salish-sea.json";
  const Scenario s = load_scenario(file);
  const Terrain& t = *s.terrain;
  ASSERT_EQ(t.cols(), 120);
  ASSERT_EQ(t.rows(), 91);
  long sea = 0;
  double top = 0;
  for (int j = 0; j < t.rows(); ++j)
    for (int i = 0; i < t.cols(); ++i) {
      EXPECT_GE(t.at(i, j), 0.0) << i << ", " << j;
      sea += t.at(i, j) <= 0 ? 1 : 0;
      top = std::max(top, t.at(i, j));
    }
  EXPECT_NEAR(static_cast<double>(sea) / (t.cols() * t.rows()), 0.444, 0.005);
  EXPECT_DOUBLE_EQ(top, 2205.0);
  const json d = page_data(render_view(s, {}, {}));
  EXPECT_TRUE(d["terrain"]["sea"].get<bool>());
  EXPECT_DOUBLE_EQ(d["terrain"]["ramp_lo"].get<double>(), 0.0);
  EXPECT_EQ(d["terrain"]["stride"].get<int>(), 1);  // 6 972 triangles: drawn whole
}

TEST(View, SeaOnADemOnly) {
  const std::vector<double> h{-5, -1, 0, 3, 8, -2, 1, 4, 9, 12, -3, 2, 5, 10, 14, -4, 3, 6, 11, 15};
  const json dem = page_data(render_view(small_grid(h, TerrainSource::Kind::File), {}, {}));
  EXPECT_TRUE(dem["terrain"]["sea"].get<bool>());
  EXPECT_DOUBLE_EQ(dem["terrain"]["ramp_lo"].get<double>(), 0.0);  // land from 0 up
  EXPECT_DOUBLE_EQ(dem["floor"].get<double>(), 0.0);
  const json grid = page_data(render_view(small_grid(h, TerrainSource::Kind::Grid), {}, {}));
  EXPECT_FALSE(grid["terrain"]["sea"].get<bool>());
  EXPECT_DOUBLE_EQ(grid["terrain"]["ramp_lo"].get<double>(), -5.0);
}

TEST(View, SeaOnADemFileWithNoData) {
  // An ESRI ASCII grid with a no-data cell (its lowest height, -3, is sea) and a hill.
  const fs::path dir = fs::temp_directory_path() / "evoprog-view-sea";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "isl.asc") << "ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\nnodata_value -9999\n"
                                    "-9999 -1 2 -3\n0 15 20 1\n-2 5 8 -1\n";
  std::ofstream(dir / "isl.json") << R"({"format": 1, "name": "isl", "bounds": {"x": [5, 35], "y": [5, 25]},
    "terrain": {"kind": "file", "path": "isl.asc"}, "start": [6, 15], "goal": [34, 15]})";
  const Scenario s = load_scenario((dir / "isl.json").string());
  const json d = page_data(render_view(s, {}, {}));
  EXPECT_TRUE(d["terrain"]["sea"].get<bool>());
  EXPECT_DOUBLE_EQ(d["terrain"]["ramp_lo"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(d["terrain"]["max"].get<double>(), 20.0);
  fs::remove_all(dir);
}

TEST(View, MarksSafeHeightNoFlyAndThreats) {
  const Scenario s = small_grid(std::vector<double>(20, 0.0), TerrainSource::Kind::Grid);
  Path3 p;  // along y = 15 at height 1 (below the safe height 2), through the no-fly zone
  for (int k = 0; k <= 38; ++k) p.push_back({1.0 + k, 15, 1});
  const json d = page_data(render_view(s, {{"low", p}}, {}));
  const json& jp = d["paths"][0];
  int unsafe = 0, nofly = 0;
  for (const auto& m : jp["marks"]) {
    if (m["kind"] == "unsafe") ++unsafe;
    if (m["kind"] == "nofly") {
      ++nofly;
      EXPECT_GT(m["x"].get<double>() + d["origin"][0].get<double>(), 18);
      EXPECT_LT(m["x"].get<double>() + d["origin"][0].get<double>(), 22);
    }
  }
  EXPECT_EQ(unsafe, jp["summary"]["unsafe"].get<int>());
  EXPECT_GT(unsafe, 20);                                      // the middle flies 1 below the required 2
  EXPECT_EQ(nofly, 4);                                        // segments 19-20 .. 22-23 cross x in (18, 22)
  EXPECT_EQ(jp["summary"]["nofly_waypoints"].get<int>(), 3);  // x = 19, 20, 21
  EXPECT_NE(jp["threat"][19].get<std::string>().find("no-fly zone 1"), std::string::npos);
  // (10, 15, 1) is 5.1 from the radar's antenna at (10, 10, 2): inside its range 6.
  EXPECT_NE(jp["threat"][9].get<std::string>().find("radar 1"), std::string::npos);
  EXPECT_EQ(jp["threat"][0].get<std::string>(), "");
  EXPECT_NEAR(jp["summary"]["length"].get<double>(), 38.0, 1e-9);
}

TEST(View, WriteChecksTheExtensionAndFolder) {
  const Scenario s = default_scenario();
  const fs::path dir = fs::temp_directory_path() / "evoprog-view-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string ok = (dir / "v.html").string();
  write_view(s, {}, {}, ok);
  EXPECT_EQ(read_all(ok), render_view(s, {}, {}));
  EXPECT_THROW(write_view(s, {}, {}, (dir / "v.htm").string()), InputError);
  EXPECT_THROW(write_view(s, {}, {}, (dir / "v.png").string()), InputError);
  EXPECT_THROW(write_view(s, {}, {}, (dir / "missing" / "v.html").string()), InputError);
  fs::remove_all(dir);
}
