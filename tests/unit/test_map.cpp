// Tests of render_map: both formats written atomically, PNG size, bad
// extension, write failure, any scale, scenarios without threats or paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "evoprog/core/error.hpp"
#include "evoprog/report/map.hpp"

namespace fs = std::filesystem;
using namespace evoprog;

namespace {

// A fresh, empty directory removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() / (std::string("evoprog-map-") + info->test_suite_name() + "-" + info->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename().string());
    return out;
  }
};

std::string read_all(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

// Width and height from a PNG's IHDR chunk; {0, 0} when it is not a PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& data) {
  static const std::string kSig("\x89PNG\r\n\x1a\n", 8);
  if (data.size() < 24 || data.compare(0, 8, kSig) != 0 || data.compare(12, 4, "IHDR") != 0) return {0, 0};
  return {be32(data, 16), be32(data, 20)};
}

// A paper-sized scenario: 150 x 100 with one hill, one threat of each kind.
Scenario small_scenario() {
  const int cols = 151, rows = 101;
  std::vector<double> h(static_cast<std::size_t>(cols * rows));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const double dx = i - 75.0, dy = j - 50.0;
      h[static_cast<std::size_t>(j * cols + i)] = 1 + 20 * std::exp(-(dx * dx + dy * dy) / (2 * 15.0 * 15.0));
    }
  Scenario s;
  s.name = "map test";
  s.bounds = {0, 150, 0, 100};
  s.terrain = std::make_shared<const Terrain>(0, 0, 1, cols, rows, std::move(h));
  s.start = {5, 5};
  s.goal = {140, 90};
  s.radars.push_back({{30, 60}, 10});
  s.missiles.push_back({{110, 30}, 8});
  s.no_fly_zones.push_back({60, 80, 10, 25});
  return s;
}

// A straight path from start to goal at `above` over the ground.
MapPath straight_path(const Scenario& s, const std::string& label, double above) {
  MapPath p{label, {}};
  for (int k = 0; k <= 40; ++k) {
    const double t = k / 40.0;
    const double x = s.start.x + t * (s.goal.x - s.start.x), y = s.start.y + t * (s.goal.y - s.start.y);
    p.waypoints.push_back({x, y, s.terrain->height(x, y) + above});
  }
  return p;
}

// A real-scale scenario: 5 km x 4 km in projected metres, heights 49-296.
Scenario real_scale_scenario() {
  const int cols = 501, rows = 401;
  const double x0 = 568000, y0 = 8838000, sp = 10;
  std::vector<double> h(static_cast<std::size_t>(cols * rows));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const double u = i / 500.0, v = j / 400.0;
      const double f = 0.5 + 0.3 * std::sin(6 * u) * std::cos(5 * v) + 0.2 * std::sin(17 * u + 3 * v);
      h[static_cast<std::size_t>(j * cols + i)] = 49 + 247 * std::clamp(f, 0.0, 1.0);
    }
  Scenario s;
  s.name = "real scale";
  s.bounds = {568000, 573000, 8838000, 8842000};
  s.terrain = std::make_shared<const Terrain>(x0, y0, sp, cols, rows, std::move(h));
  s.start = {568500, 8838500};
  s.goal = {572500, 8841500};
  s.radars.push_back({{570000, 8840000}, 400});
  s.missiles.push_back({{571500, 8839000}, 350});
  s.no_fly_zones.push_back({569000, 569600, 8840500, 8841400});
  s.safe_height = 20;
  return s;
}

}  // namespace

TEST(MapRender, WritesSvgAndPng) {
  TempDir dir;
  const Scenario s = small_scenario();
  const std::vector<MapPath> paths{straight_path(s, "straight", 5), straight_path(s, "high", 12)};
  MapOptions opt;
  opt.width = 800;
  render_map(s, paths, opt, dir.file("m.svg"));
  render_map(s, paths, opt, dir.file("m.png"));

  ASSERT_TRUE(fs::exists(dir.file("m.svg")));
  ASSERT_TRUE(fs::exists(dir.file("m.png")));
  const std::string svg = read_all(dir.file("m.svg"));
  const std::string png = read_all(dir.file("m.png"));
  EXPECT_FALSE(svg.empty());
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<image"), std::string::npos);  // the relief is embedded as a raster
  const auto [w, h] = png_size(png);
  EXPECT_EQ(w, 800u);
  EXPECT_GT(h, 800u * 100 / 150);  // top view at the map's aspect ratio plus the profile below
}

// Paths of different missions (MapOptions::path_ends, the missions suite):
// each path's own start is marked, the scenario's is not. Counted on the SVG
// as the start markers' fill (kStart, 0x1fa31f), the legend's swatch included.
TEST(MapRender, PathEndsMarkEachPathsOwnStart) {
  TempDir dir;
  Scenario s = small_scenario();
  std::vector<MapPath> paths;
  for (int k = 0; k < 3; ++k) {
    Scenario one = s;
    one.start = {s.start.x + 10 * k, s.start.y + 5};
    one.goal = {s.goal.x - 8 * k, s.goal.y - 5};
    paths.push_back(straight_path(one, "mission " + std::to_string(k + 1), 5));
  }
  const auto starts = [&](bool own) {
    MapOptions opt;
    opt.path_ends = own;
    const std::string f = dir.file(own ? "own.svg" : "scenario.svg");
    render_map(s, paths, opt, f);
    const std::string svg = read_all(f), fill = "fill:rgb(12.156863%,63.921569%,12.156863%)";
    int n = 0;
    for (auto at = svg.find(fill); at != std::string::npos; at = svg.find(fill, at + 1)) ++n;
    return n;
  };
  const int scenario_only = starts(false), own = starts(true);
  EXPECT_GE(scenario_only, 1);
  EXPECT_EQ(own - scenario_only, 2);  // three markers instead of one
}

TEST(MapRender, UppercaseExtensionAccepted) {
  TempDir dir;
  render_map(small_scenario(), {}, {}, dir.file("m.PNG"));
  EXPECT_EQ(png_size(read_all(dir.file("m.PNG"))).first, 1000u);
}

TEST(MapRender, NoTemporaryFileLeftBehind) {
  TempDir dir;
  const Scenario s = small_scenario();
  render_map(s, {straight_path(s, "a", 5)}, {}, dir.file("a.png"));
  render_map(s, {straight_path(s, "a", 5)}, {}, dir.file("a.svg"));
  render_map(s, {}, {}, dir.file("a.png"));  // overwrite in place
  auto names = dir.entries();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.png", "a.svg"}));
}

TEST(MapRender, UnknownExtensionThrowsAndWritesNothing) {
  TempDir dir;
  const std::string target = dir.file("map.xyz");
  try {
    render_map(small_scenario(), {}, {}, target);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(target), std::string::npos) << msg;
    EXPECT_NE(msg.find("'.xyz'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(".svg or .png"), std::string::npos) << msg;
  }
  EXPECT_THROW(render_map(small_scenario(), {}, {}, dir.file("noext")), InputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(MapRender, WriteFailureNamesThePath) {
  TempDir dir;
  const std::string target = dir.file("missing-dir/map.png");
  try {
    render_map(small_scenario(), {}, {}, target);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.entries().size(), 0u);
}

TEST(MapRender, WidthOutOfRangeThrows) {
  TempDir dir;
  MapOptions opt;
  opt.width = 10;
  EXPECT_THROW(render_map(small_scenario(), {}, opt, dir.file("m.png")), InputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(MapRender, NonFiniteBoundsThrow) {
  TempDir dir;
  Scenario s = small_scenario();
  s.bounds.x1 = std::nan("");
  EXPECT_THROW(render_map(s, {}, {}, dir.file("m.png")), InputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(MapRender, ProfilePanelOnlyWithPaths) {
  TempDir dir;
  const Scenario s = small_scenario();
  MapOptions with, without;
  without.profile = false;
  render_map(s, {}, with, dir.file("none.png"));
  render_map(s, {straight_path(s, "p", 5)}, without, dir.file("off.png"));
  render_map(s, {straight_path(s, "p", 5)}, with, dir.file("on.png"));
  const auto none = png_size(read_all(dir.file("none.png")));
  const auto off = png_size(read_all(dir.file("off.png")));
  const auto on = png_size(read_all(dir.file("on.png")));
  EXPECT_EQ(none.second, off.second);
  EXPECT_GT(on.second, off.second + 100);
}

TEST(MapRender, Deterministic) {
  TempDir dir;
  const Scenario s = small_scenario();
  const std::vector<MapPath> paths{straight_path(s, "p", 5)};
  render_map(s, paths, {}, dir.file("a.png"));
  render_map(s, paths, {}, dir.file("b.png"));
  EXPECT_EQ(read_all(dir.file("a.png")), read_all(dir.file("b.png")));
}

TEST(MapRender, NoThreatsNoPathsFlatTerrain) {
  TempDir dir;
  Scenario s = small_scenario();
  s.radars.clear();
  s.missiles.clear();
  s.no_fly_zones.clear();
  s.terrain = std::make_shared<const Terrain>(0, 0, 1, 151, 101, std::vector<double>(151 * 101, 3.0));
  s.name.clear();
  EXPECT_NO_THROW(render_map(s, {}, {}, dir.file("flat.svg")));
  EXPECT_NO_THROW(render_map(s, {}, {}, dir.file("flat.png")));
  EXPECT_EQ(png_size(read_all(dir.file("flat.png"))).first, 1000u);
}

TEST(MapRender, DegeneratePaths) {
  TempDir dir;
  const Scenario s = small_scenario();
  MapPath empty{"empty", {}};
  MapPath one{"one point", {}};
  one.waypoints.push_back({20, 20, 10});
  MapPath holes = straight_path(s, "with a non-finite point", 5);
  holes.waypoints.x[3] = std::nan("");
  EXPECT_NO_THROW(render_map(s, {empty, one, holes}, {}, dir.file("d.png")));
  EXPECT_NO_THROW(render_map(s, {one}, {}, dir.file("d.svg")));
}

TEST(MapRender, RealScaleScenario) {
  TempDir dir;
  const Scenario s = real_scale_scenario();
  std::vector<MapPath> paths{{"direct", {}}, {"detour", {}}};
  for (int k = 0; k <= 30; ++k) {
    const double t = k / 30.0;
    const double x = s.start.x + t * (s.goal.x - s.start.x), y = s.start.y + t * (s.goal.y - s.start.y);
    paths[0].waypoints.push_back({x, y, s.terrain->height(x, y) + 60});
    const double bend = 900 * std::sin(t * 3.14159265358979);
    paths[1].waypoints.push_back({x + bend, y - bend, s.terrain->height(x + bend, y - bend) + 100});
  }
  MapOptions opt;
  opt.width = 1200;
  opt.title = "real-scale terrain";
  EXPECT_NO_THROW(render_map(s, paths, opt, dir.file("real.png")));
  EXPECT_NO_THROW(render_map(s, paths, opt, dir.file("real.svg")));
  EXPECT_EQ(png_size(read_all(dir.file("real.png"))).first, 1200u);
  EXPECT_NE(read_all(dir.file("real.svg")).find("<svg"), std::string::npos);
}
