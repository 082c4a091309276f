// Terrain sources and the scenario generator: DEM files (ESRI ASCII grid and
// GeoTIFF), perlin terrain and the presets of the paper's section V.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "evoprog/core/error.hpp"
#include "evoprog/scenario/dem.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/scenario/io.hpp"
#include "evoprog/scenario/perlin.hpp"
#include "evoprog/scenario/terrain.hpp"

namespace fs = std::filesystem;
using namespace evoprog;

namespace {

// A fresh folder under the system's temporary directory, removed at the end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("evoprog-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                                        std::to_string(std::hash<std::string>{}(fs::current_path().string()) % 100000));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Writes `text` to `name` inside the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

// 4 x 3 cells of 10 with a lower-left corner at (100, 200); the first row is the north.
const char* kAsc =
    "ncols 4\n"
    "nrows 3\n"
    "xllcorner 100\n"
    "yllcorner 200\n"
    "cellsize 10\n"
    "NODATA_value -9999\n"
    "1 2 3 4\n"
    "5 6 7 8\n"
    "9 10 11 -9999\n";

// The message of the InputError that `f` throws ("" if it throws none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// FNV-1a over the heights rounded to 1e-6 (robust to last-bit libm differences).
std::uint64_t height_hash(const Terrain& t) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (double v : t.heights()) {
    const auto q = static_cast<std::uint64_t>(std::llround(v * 1e6));
    for (int b = 0; b < 8; ++b) {
      h ^= (q >> (8 * b)) & 0xFF;
      h *= 0x100000001B3ULL;
    }
  }
  return h;
}

// The scenario format's example terrain (spec/scenario-format.md).
TerrainSource example_source(std::uint64_t seed) {
  TerrainSource src;
  src.kind = TerrainSource::Kind::Perlin;
  src.seed = seed;
  src.layers = {{30, 20}, {4, 2}, {1, 0.5}};
  src.shape_root = 2;
  src.shape_power = 2.5;
  return src;
}

constexpr Rect kPaperBounds{0, 150, 0, 100};

}  // namespace

// ---------------------------------------------------------------- DEM files

TEST(DemAscii, OriginSpacingAndRowOrder) {
  TempDir dir;
  const Terrain t = load_dem(dir.write("g.asc", kAsc), "s.json: terrain.path");
  EXPECT_EQ(t.cols(), 4);
  EXPECT_EQ(t.rows(), 3);
  EXPECT_DOUBLE_EQ(t.spacing(), 10);
  // Cell centres: the corner plus half a cell.
  EXPECT_DOUBLE_EQ(t.x0(), 105);
  EXPECT_DOUBLE_EQ(t.y0(), 205);
  // Row 0 is the southernmost, i.e. the last row of the file.
  EXPECT_DOUBLE_EQ(t.at(0, 0), 9);
  EXPECT_DOUBLE_EQ(t.at(2, 0), 11);
  EXPECT_DOUBLE_EQ(t.at(0, 2), 1);
  EXPECT_DOUBLE_EQ(t.at(3, 2), 4);
  EXPECT_DOUBLE_EQ(t.height(125, 215), 7);  // grid point (2, 1)
  // (112, 208): u = 0.7, v = 0.3 in cell (0, 0), lower triangle:
  // 9 + 0.7 * (10 - 9) + 0.3 * (6 - 10) = 8.5.
  EXPECT_NEAR(t.height(112, 208), 8.5, 1e-12);
}

TEST(DemAscii, NoDataTakesTheLowestValidHeight) {
  TempDir dir;
  const Terrain t = load_dem(dir.write("g.asc", kAsc), "f");
  EXPECT_DOUBLE_EQ(t.at(3, 0), 1);
  EXPECT_DOUBLE_EQ(t.min_height(), 1);
  EXPECT_DOUBLE_EQ(t.max_height(), 11);
  // Non-finite values count as no-data too.
  const Terrain u = load_dem(dir.write("n.asc",
                                       "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
                                       "nan 4\n3 inf\n"),
                             "f");
  EXPECT_DOUBLE_EQ(u.at(0, 1), 3);
  EXPECT_DOUBLE_EQ(u.at(1, 0), 3);
  EXPECT_DOUBLE_EQ(u.at(1, 1), 4);
}

TEST(DemAscii, CentreKeysAndCaseInsensitiveHeader) {
  TempDir dir;
  const Terrain t = load_dem(dir.write("g.ASC",
                                       "NCOLS 3\r\nNROWS 2\r\nXLLCENTER -5\r\nYllCenter 7.5\r\nCELLSIZE 2.5\r\n"
                                       "1 2 3\r\n4 5 6\r\n"),
                             "f");
  EXPECT_DOUBLE_EQ(t.x0(), -5);
  EXPECT_DOUBLE_EQ(t.y0(), 7.5);
  EXPECT_DOUBLE_EQ(t.spacing(), 2.5);
  EXPECT_DOUBLE_EQ(t.at(0, 0), 4);
  EXPECT_DOUBLE_EQ(t.at(2, 1), 3);
}

TEST(DemAscii, ErrorsNameTheFieldAndTheFile) {
  TempDir dir;
  const std::string field = "scen.json: terrain.path";
  const std::string bad_header =
      dir.write("h.asc", "ncols four\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4\n");
  std::string m = input_error([&] { load_dem(bad_header, field); });
  EXPECT_NE(m.find(field), std::string::npos) << m;
  EXPECT_NE(m.find(bad_header), std::string::npos) << m;
  EXPECT_NE(m.find("malformed header"), std::string::npos) << m;

  const std::string no_size = dir.write("c.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\n1 2\n3 4\n");
  m = input_error([&] { load_dem(no_size, field); });
  EXPECT_NE(m.find("cellsize"), std::string::npos) << m;

  const std::string short_data = dir.write("s.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3\n");
  m = input_error([&] { load_dem(short_data, field); });
  EXPECT_NE(m.find(short_data), std::string::npos) << m;
  EXPECT_NE(m.find("wrong number of values"), std::string::npos) << m;
  EXPECT_NE(m.find("found 3"), std::string::npos) << m;

  const std::string long_data =
      dir.write("l.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4\n5\n");
  m = input_error([&] { load_dem(long_data, field); });
  EXPECT_NE(m.find("wrong number of values"), std::string::npos) << m;

  const std::string word = dir.write("w.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 x\n");
  m = input_error([&] { load_dem(word, field); });
  EXPECT_NE(m.find("'x' is not a number"), std::string::npos) << m;

  const std::string tiny = dir.write("t.asc", "ncols 1\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1\n2\n");
  m = input_error([&] { load_dem(tiny, field); });
  EXPECT_NE(m.find("fewer than 2x2"), std::string::npos) << m;

  const std::string missing = dir.path("absent.asc");
  m = input_error([&] { load_dem(missing, field); });
  EXPECT_NE(m.find(field + ": cannot open '" + missing + "'"), std::string::npos) << m;
}

TEST(DemGdal, ReadsWhatTheAsciiParserReads) {
  // Same grid, but a name GDAL must recognise by content: exercises the
  // geotransform, row order and no-data handling of the GDAL path.
  TempDir dir;
  const Terrain a = load_dem(dir.write("g.asc", kAsc), "f");
  const Terrain g = load_dem(dir.write("g.grid", kAsc), "f");
  EXPECT_EQ(g.cols(), a.cols());
  EXPECT_EQ(g.rows(), a.rows());
  EXPECT_DOUBLE_EQ(g.x0(), a.x0());
  EXPECT_DOUBLE_EQ(g.y0(), a.y0());
  EXPECT_DOUBLE_EQ(g.spacing(), a.spacing());
  EXPECT_EQ(g.heights(), a.heights());
}

TEST(DemLimits, MaxCellsIsHonouredByBothReaders) {
  // 4 x 3 = 12 cells: read under a limit of 12, refused under 11 (the limit
  // the GeoTIFF fuzzer lowers, docs/robustness.md), by the ASCII and GDAL paths.
  TempDir dir;
  for (const std::string name : {"g.asc", "g.grid"}) {
    const std::string file = dir.write(name, kAsc);
    EXPECT_EQ(load_dem(file, "f", false, 12).cols(), 4) << name;
    const std::string m = input_error([&] { load_dem(file, "f", false, 11); });
    EXPECT_NE(m.find("4 x 3 cells, more than the 11 an elevation model may have"), std::string::npos) << name << m;
  }
}

TEST(DemGdal, UnreadableFileNamesIt) {
  TempDir dir;
  const std::string junk = dir.write("junk.tif", "this is not a raster");
  const std::string m = input_error([&] { load_dem(junk, "scen.json: terrain.path"); });
  EXPECT_NE(m.find("scen.json: terrain.path: cannot open '" + junk + "'"), std::string::npos) << m;
  const std::string missing = dir.path("x.tif");
  const std::string m2 = input_error([&] { load_dem(missing, "scen.json: terrain.path"); });
  EXPECT_NE(m2.find("cannot open '" + missing + "': No such file"), std::string::npos) << m2;
}

TEST(DemGdal, TifNameIsReadAsGeoTiffOnly) {
  // An ESRI ASCII grid that GDAL's AAIGrid driver reads under another name is
  // refused under a .tif name (docs/formats.md, "Terrain files").
  TempDir dir;
  const std::string grid = "ncols 3\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n4 5 6\n7 8 9\n";
  const Terrain t = load_dem(dir.write("grid.grd", grid), "f");
  EXPECT_EQ(t.cols(), 3);
  const std::string tif = dir.write("grid.TIF", grid);
  const std::string m = input_error([&] { load_dem(tif, "scen.json: terrain.path"); });
  EXPECT_NE(m.find("scen.json: terrain.path: cannot open '" + tif + "': not a GeoTIFF"), std::string::npos) << m;
}

TEST(DemGdal, ChristmasIsland) {
  const std::string tif = std::string(EVOPROG_DATA_DIR) + "/dem/christmas-island-5m.tif";
  const Terrain t = load_dem(tif, "f");
  EXPECT_EQ(t.cols(), 1045);
  EXPECT_EQ(t.rows(), 879);
  EXPECT_DOUBLE_EQ(t.spacing(), 5);
  // Geotransform origin (566710, 8842640), north-up: the centre of the
  // south-west cell is half a cell in from the corner.
  EXPECT_NEAR(t.x0(), 566712.5, 1e-6);
  EXPECT_NEAR(t.y0(), 8842640 - 879 * 5 + 2.5, 1e-6);
  EXPECT_NEAR(t.min_height(), 48.92, 0.01);
  EXPECT_NEAR(t.max_height(), 296.04, 0.01);
  // SPSO benchmark pixels (column 200, row 100) and (800, 800), rows counted
  // from the north, 1-based, looked up at their cell centres.
  EXPECT_NEAR(t.height(566710 + 199.5 * 5, 8842640 - 99.5 * 5), 216.926, 1e-3);
  EXPECT_NEAR(t.height(566710 + 799.5 * 5, 8842640 - 799.5 * 5), 166.528, 1e-3);
}

TEST(DemExample, ChristmasIslandScenarioLoads) {
  const std::string file = std::string(EVOPROG_SOURCE_DIR) + "/examples/christmas-island.json";
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.terrain_source.kind, TerrainSource::Kind::File);
  EXPECT_EQ(s.terrain->cols(), 1045);
  EXPECT_DOUBLE_EQ(s.safe_height, 30);
  EXPECT_NEAR(s.start3().z, 216.926, 1e-3);
  EXPECT_NEAR(s.goal3().z, 166.528, 1e-3);
  for (const Rect& r : s.no_fly_zones) {
    EXPECT_FALSE(r.contains(s.start.x, s.start.y));
    EXPECT_FALSE(r.contains(s.goal.x, s.goal.y));
  }
}

// ---------------------------------------------------------------- perlin

TEST(PerlinNoise, DeterministicBoundedAndZeroOnTheLattice) {
  const GradientNoise a(3), b(3), c(4);
  double lo = 0, hi = 0;
  bool differs = false;
  for (int k = 0; k < 20000; ++k) {
    const double x = -40.0 + 0.0137 * k, y = 25.0 - 0.0071 * k;
    const double v = a(x, y);
    EXPECT_EQ(v, b(x, y));
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    differs = differs || v != c(x, y);
  }
  EXPECT_GE(lo, -1.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(lo, -0.3);
  EXPECT_GT(hi, 0.3);
  EXPECT_TRUE(differs);
  EXPECT_EQ(a(5, -7), 0.0);
  EXPECT_EQ(a(300, 2), 0.0);
}

TEST(PerlinTerrain, GoldenHeights) {
  // Guards "the same seed gives the same terrain on every machine and in every
  // version": a change here changes every perlin scenario file's meaning.
  const Terrain t = make_perlin_terrain(example_source(7), kPaperBounds);
  EXPECT_EQ(t.cols(), 601);
  EXPECT_EQ(t.rows(), 401);
  EXPECT_EQ(height_hash(t), 3928187300809106057ULL);
  EXPECT_NEAR(t.at(0, 0), 2.7881091872887942, 1e-9);
  EXPECT_NEAR(t.max_height(), 32.64184358798294, 1e-9);
}

TEST(PerlinTerrain, SeedDecides) {
  const Terrain a = make_perlin_terrain(example_source(11), kPaperBounds);
  const Terrain b = make_perlin_terrain(example_source(11), kPaperBounds);
  const Terrain c = make_perlin_terrain(example_source(12), kPaperBounds);
  EXPECT_EQ(a.heights(), b.heights());
  EXPECT_NE(a.heights(), c.heights());
}

TEST(PerlinTerrain, LowestPointIsZero) {
  for (std::uint64_t seed : {0, 1, 2, 99}) {
    const Terrain t = make_perlin_terrain(example_source(seed), kPaperBounds);
    EXPECT_EQ(t.min_height(), 0.0);
    EXPECT_GT(t.max_height(), 5.0);
    for (double v : t.heights()) ASSERT_TRUE(std::isfinite(v));
  }
}

TEST(PerlinTerrain, SpacingRuleAndCoverage) {
  TerrainSource src = example_source(1);
  // min period / 4 = 0.25 beats extent / 1024 = 0.146.
  Terrain t = make_perlin_terrain(src, kPaperBounds);
  EXPECT_DOUBLE_EQ(t.spacing(), 0.25);
  EXPECT_DOUBLE_EQ(t.x0(), 0);
  EXPECT_DOUBLE_EQ(t.y0(), 0);
  EXPECT_DOUBLE_EQ(t.x_max(), 150);
  EXPECT_DOUBLE_EQ(t.y_max(), 100);
  // extent / 1024 = 9.765625 beats min period / 4 = 1.
  src.layers = {{400, 50}, {4, 1}};
  t = make_perlin_terrain(src, Rect{0, 10000, -500, 2000});
  EXPECT_DOUBLE_EQ(t.spacing(), 10000.0 / 1024.0);
  EXPECT_EQ(t.cols(), 1025);
  EXPECT_EQ(t.rows(), 257);  // ceil(2500 / 9.765625) + 1
  EXPECT_DOUBLE_EQ(t.y0(), -500);
  // A side that is not a multiple of the spacing is still covered.
  src.layers = {{8, 3}};
  const Rect odd{1, 11.3, 2, 5.5};
  t = make_perlin_terrain(src, odd);
  EXPECT_DOUBLE_EQ(t.spacing(), 2);
  EXPECT_EQ(t.cols(), 7);
  EXPECT_EQ(t.rows(), 3);
  EXPECT_GE(t.x_max(), odd.x1);
  EXPECT_GE(t.y_max(), odd.y1);
}

// ---------------------------------------------------------------- generator

namespace {

bool same_sites(const std::vector<Site>& a, const std::vector<Site>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].center == b[i].center) || a[i].radius != b[i].radius) return false;
  return true;
}

// 4-connected BFS over the integer points of the bounds, avoiding the inside
// of every no-fly zone: an independent check that a corridor exists.
bool bfs_solvable(const Scenario& s) {
  const int nx = static_cast<int>(s.bounds.x1 - s.bounds.x0) + 1, ny = static_cast<int>(s.bounds.y1 - s.bounds.y0) + 1;
  std::vector<char> seen(static_cast<std::size_t>(nx * ny), 0);
  auto free_at = [&](int i, int j) {
    for (const Rect& r : s.no_fly_zones)
      if (r.contains_open(s.bounds.x0 + i, s.bounds.y0 + j)) return false;
    return true;
  };
  const int si = static_cast<int>(s.start.x), sj = static_cast<int>(s.start.y);
  const int gi = static_cast<int>(s.goal.x), gj = static_cast<int>(s.goal.y);
  std::deque<std::pair<int, int>> q{{si, sj}};
  seen[static_cast<std::size_t>(sj * nx + si)] = 1;
  while (!q.empty()) {
    auto [i, j] = q.front();
    q.pop_front();
    if (i == gi && j == gj) return true;
    const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const int a = i + di[d], b = j + dj[d];
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      auto& v = seen[static_cast<std::size_t>(b * nx + a)];
      if (v || !free_at(a, b)) continue;
      v = 1;
      q.emplace_back(a, b);
    }
  }
  return false;
}

// Distance from p to the start-goal segment.
double to_segment(const Scenario& s, Vec2 p) {
  const double dx = s.goal.x - s.start.x, dy = s.goal.y - s.start.y;
  const double t = std::clamp(((p.x - s.start.x) * dx + (p.y - s.start.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p.x - s.start.x - t * dx, p.y - s.start.y - t * dy);
}

}  // namespace

TEST(GeneratorPresets, ListAndCounts) {
  struct Want {
    const char* name;
    std::size_t radars, missiles, nfz;
  };
  const Want want[] = {{"default", 3, 3, 2},  {"base", 0, 0, 0},   {"high-mountain", 0, 0, 0}, {"canyon", 0, 0, 0},
                       {"hills", 0, 0, 0},    {"sparse", 1, 1, 1}, {"moderate", 4, 4, 4},      {"more", 5, 5, 7},
                       {"dense", 10, 10, 10}, {"case1", 6, 6, 5},  {"case2", 2, 2, 12},        {"case3", 8, 8, 0},
                       {"case4", 10, 10, 10}};
  const auto& list = presets();
  ASSERT_EQ(list.size(), std::size(want));
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(list[i].name, want[i].name);
    EXPECT_FALSE(list[i].description.empty());
    for (std::uint64_t seed : {1, 2}) {
      const Scenario s = generate_preset(list[i].name, seed);
      EXPECT_EQ(s.name, list[i].name + "-" + std::to_string(seed));
      EXPECT_EQ(s.radars.size(), want[i].radars) << s.name;
      EXPECT_EQ(s.missiles.size(), want[i].missiles) << s.name;
      EXPECT_EQ(s.no_fly_zones.size(), want[i].nfz) << s.name;
      EXPECT_EQ(s.bounds, kPaperBounds);
      EXPECT_EQ(s.start, (Vec2{0, 0}));
      EXPECT_EQ(s.goal, (Vec2{100, 70}));
      EXPECT_FALSE(s.start_z.has_value());
      EXPECT_FALSE(s.goal_z.has_value());
      EXPECT_DOUBLE_EQ(s.safe_height, 2);
      EXPECT_EQ(s.weights, kPaperWeights);
      ASSERT_TRUE(s.terrain);
      EXPECT_LE(s.terrain->x0(), 0);
      EXPECT_LE(s.terrain->y0(), 0);
      EXPECT_GE(s.terrain->x_max(), 150);
      EXPECT_GE(s.terrain->y_max(), 100);
      EXPECT_EQ(s.terrain->min_height(), 0);
    }
  }
}

TEST(GeneratorPresets, SameSeedSameScenario) {
  for (const auto& p : presets()) {
    const Scenario a = generate_preset(p.name, 42), b = generate_preset(p.name, 42);
    EXPECT_TRUE(same_sites(a.radars, b.radars)) << p.name;
    EXPECT_TRUE(same_sites(a.missiles, b.missiles)) << p.name;
    EXPECT_EQ(a.no_fly_zones, b.no_fly_zones) << p.name;
    EXPECT_EQ(a.terrain->heights(), b.terrain->heights()) << p.name;
  }
}

TEST(GeneratorPresets, DifferentSeedsDiffer) {
  for (const auto& p : presets()) {
    const Scenario a = generate_preset(p.name, 5), b = generate_preset(p.name, 6);
    EXPECT_NE(a.terrain->heights(), b.terrain->heights()) << p.name;
    if (p.name == "default") continue;  // a fixed layout
    if (!a.radars.empty()) {
      EXPECT_FALSE(same_sites(a.radars, b.radars)) << p.name;
    }
    if (!a.no_fly_zones.empty()) {
      EXPECT_NE(a.no_fly_zones, b.no_fly_zones) << p.name;
    }
  }
}

TEST(GeneratorPresets, StartAndGoalAreClearAndTheMissionIsSolvable) {
  for (const auto& p : presets())
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const Scenario s = generate_preset(p.name, seed);
      for (const Vec2 e : {s.start, s.goal}) {
        for (const Rect& r : s.no_fly_zones) {
          const Rect grown{r.x0 - 5, r.x1 + 5, r.y0 - 5, r.y1 + 5};
          EXPECT_FALSE(grown.contains_open(e.x, e.y)) << s.name;
          EXPECT_TRUE(r.x0 >= 0 && r.x1 <= 150 && r.y0 >= 0 && r.y1 <= 100) << s.name;
          EXPECT_GE(r.x1 - r.x0, 10 - 1e-9) << s.name;
          EXPECT_LE(r.x1 - r.x0, 18 + 1e-9) << s.name;
        }
        for (const auto* sites : {&s.radars, &s.missiles})
          for (const Site& c : *sites) {
            EXPECT_GE(std::hypot(c.center.x - e.x, c.center.y - e.y), c.radius + 2.99) << s.name;
            if (p.name != "default") {  // the default's layout is hand-placed
              EXPECT_TRUE(c.radius >= 2 && c.radius <= 12) << s.name;
            }
          }
      }
      EXPECT_TRUE(bfs_solvable(s)) << s.name;
    }
}

TEST(GeneratorPresets, ThreatsMostlyNearTheStartGoalLine) {
  int near = 0, total = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Scenario s = generate_preset("dense", seed);
    for (const auto* sites : {&s.radars, &s.missiles})
      for (const Site& c : *sites) {
        ++total;
        near += to_segment(s, c.center) <= 30;
      }
    for (const Rect& r : s.no_fly_zones) {
      ++total;
      near += to_segment(s, {(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2}) <= 30;
    }
  }
  EXPECT_GT(near, total * 7 / 10) << near << " of " << total;
}

TEST(GeneratorPresets, DefaultIsAMeaningfulTest) {
  const Scenario s = default_scenario();
  EXPECT_EQ(s.name, "default-1");
  const Scenario d = generate_preset("default", 1);
  EXPECT_EQ(s.terrain->heights(), d.terrain->heights());
  EXPECT_EQ(s.no_fly_zones, d.no_fly_zones);
  // The straight line from start to goal crosses a no-fly zone.
  bool crosses = false;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k / 1000.0;
    for (const Rect& r : s.no_fly_zones) crosses = crosses || r.contains_open(100 * t, 70 * t);
  }
  EXPECT_TRUE(crosses);
  // Its layout is fixed; only the terrain follows the seed.
  const Scenario other = generate_preset("default", 9);
  EXPECT_EQ(other.no_fly_zones, s.no_fly_zones);
  EXPECT_TRUE(same_sites(other.radars, s.radars));
}

TEST(GeneratorPresets, DensitySuiteSharesTheBaseTerrain) {
  const Scenario base = generate_preset("base", 3);
  for (const char* name : {"default", "sparse", "moderate", "more", "dense", "case1", "case2", "case3"})
    EXPECT_EQ(generate_preset(name, 3).terrain->heights(), base.terrain->heights()) << name;
  EXPECT_GT(generate_preset("high-mountain", 3).terrain->max_height(), 1.5 * base.terrain->max_height());
  EXPECT_LT(generate_preset("hills", 3).terrain->max_height(), base.terrain->max_height());
  EXPECT_GT(generate_preset("case4", 3).terrain->max_height(), base.terrain->max_height());
}

TEST(GeneratorPresets, CanyonIsADeepValleyThroughStartAndGoal) {
  const Scenario s = generate_preset("canyon", 1);
  EXPECT_EQ(s.terrain_source.kind, TerrainSource::Kind::Grid);
  const Terrain& t = *s.terrain;
  EXPECT_LT(s.start3().z, 3);
  EXPECT_LT(s.goal3().z, 3);
  // Most of the map is plateau well above the floor.
  int high = 0;
  for (double v : t.heights()) high += v > 12;
  EXPECT_GT(high, static_cast<int>(t.heights().size()) / 2);
}

TEST(GeneratorPresets, TerrainSourceReproducesTheTerrain) {
  for (const auto& p : presets()) {
    const Scenario s = generate_preset(p.name, 8);
    if (p.name == "canyon") continue;
    ASSERT_EQ(s.terrain_source.kind, TerrainSource::Kind::Perlin) << p.name;
    EXPECT_EQ(make_perlin_terrain(s.terrain_source, s.bounds).heights(), s.terrain->heights()) << p.name;
  }
}

TEST(GeneratorPresets, WrittenBackAndReadAgainIsTheSame) {
  for (const auto& p : presets()) {
    const Scenario s = generate_preset(p.name, 4);
    const nlohmann::json j = scenario_to_json(s);
    const Scenario r = scenario_from_json(nlohmann::json::parse(j.dump()), p.name + ".json", "");
    EXPECT_EQ(r.name, s.name);
    EXPECT_EQ(r.terrain->heights(), s.terrain->heights()) << p.name;
    EXPECT_DOUBLE_EQ(r.terrain->spacing(), s.terrain->spacing()) << p.name;
    EXPECT_TRUE(same_sites(r.radars, s.radars)) << p.name;
    EXPECT_TRUE(same_sites(r.missiles, s.missiles)) << p.name;
    EXPECT_EQ(r.no_fly_zones, s.no_fly_zones) << p.name;
  }
}

TEST(GeneratorPresets, UnknownPresetListsTheKnownOnes) {
  try {
    generate_preset("mountains", 1);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown preset 'mountains'"), std::string::npos) << m;
    EXPECT_NE(m.find("known: default, base, high-mountain, canyon, hills, sparse, moderate, more, dense, case1, "
                     "case2, case3, case4"),
              std::string::npos)
        << m;
  }
}

// heights_at is the cost model's ground pass: on every code path (the AVX2
// pairs, the AVX-512 gathers, the scalar loop) it must give height()'s bits,
// also off the grid, on its edges, for NaN and infinities and for every
// remainder of the vector length.
TEST(TerrainHeights, VectorPassEqualsHeightBitForBit) {
  std::vector<double> h(static_cast<std::size_t>(7 * 5));
  for (std::size_t i = 0; i < h.size(); ++i)
    h[i] = std::sin(0.7 * static_cast<double>(i)) * 10.0 + 0.1 * static_cast<double>(i);
  const Terrain t(-2.0, 3.0, 0.5, 7, 5, h);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> xs{-2.0, -1.75, 1.0, 1.0 - 1e-12, -5.0, 9.0, nan, inf, -inf, -0.0, 0.3, -1.2, 0.999, 1.0001};
  std::vector<double> ys{3.0, 3.25, 5.0, 5.0, 1.0, 7.5, 4.0, 4.0, 4.0, nan, inf, -inf, 4.6, 3.9};
  std::uint64_t s = 12345;
  for (int k = 0; k < 200; ++k) {  // grid points, cell diagonals and random points across and around the grid
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    const double r1 = static_cast<double>(s >> 11) / 9007199254740992.0;
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    const double r2 = static_cast<double>(s >> 11) / 9007199254740992.0;
    const double x = k % 3 == 0 ? -2.0 + 0.5 * (k % 7) : -3.0 + 6.0 * r1;
    xs.push_back(x);
    ys.push_back(k % 3 == 0 ? 3.0 + 0.5 * (k % 5) : (k % 3 == 1 ? 3.0 + (x + 2.0) : 2.0 + 4.0 * r2));
  }
  for (std::size_t n = 0; n <= xs.size(); n += n < 16 ? 1 : 37) {
    std::vector<double> out(n + 1, -7.0);
    t.heights_at(xs.data(), ys.data(), static_cast<int>(n), out.data());
    for (std::size_t k = 0; k < n; ++k) {
      const double want = t.height(xs[k], ys[k]);
      if (std::isnan(want))
        EXPECT_TRUE(std::isnan(out[k])) << "n " << n << " k " << k;
      else
        EXPECT_EQ(std::bit_cast<std::uint64_t>(out[k]), std::bit_cast<std::uint64_t>(want))
            << "n " << n << " k " << k << " at (" << xs[k] << ", " << ys[k] << ")";
    }
    EXPECT_EQ(out[n], -7.0) << "wrote past n = " << n;
  }
}
