#pragma once
// A scenario (scenario format 1, ../shared/spec/scenario-format.md; paper
// section II.A): mission space, terrain, threats, start and goal, UAV limits and
// objective weights. Pure data; the loader validates it.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evoprog/core/vec.hpp"
#include "evoprog/scenario/terrain.hpp"

namespace evoprog {

/// A ground site (radar or missile) at `center` with a positive `radius`.
struct Site {
  Vec2 center;
  double radius = 0;
};

/// How the terrain was described in the file; kept so that a scenario can be
/// written back exactly as it was read.
struct TerrainSource {
  enum class Kind { Perlin, Grid, File };
  Kind kind = Kind::Grid;
  // perlin
  std::uint64_t seed = 0;
  struct Layer {
    double period = 1, amplitude = 1;
  };
  std::vector<Layer> layers;
  double shape_root = 2, shape_power = 2.5;
  // file
  std::string path;           ///< as written in the scenario
  std::string resolved_path;  ///< absolute or relative to the working directory
  /// "coordinates": "pixel": x = column 1..cols, y = row 1..rows counted from the
  /// first stored row, no-data and negative heights 0 (SPSO's convention, docs/spso.md).
  bool pixel = false;
};

/// The SPSO cost model's settings (scenario field "cost_model" with kind
/// "spso", docs/formats.md): Phung & Ha 2021, ../shared/spec/spso-benchmark.md.
struct SpsoSettings {
  std::vector<Site> threats;                   ///< infinite vertical cylinders (centre, radius R)
  double h_min = 100, h_max = 200;             ///< allowed height above the ground of the free waypoints
  double h_ref = 150;                          ///< J3's reference height above the ground
  int waypoints = 10;                          ///< free waypoints between start and goal
  std::array<double, 4> weights{5, 1, 10, 1};  ///< of J1 (length), J2 (threat), J3 (altitude), J4 (smoothness)
  double drone_size = 1, danger = 10;          ///< J2: infinite below R + size, zero beyond R + size + danger
  double angle_limit_deg = 45;                 ///< J4: turning and climb-angle changes above it are added
};

/// The weights w1..w5 of length, altitude, radar, missile and turning (paper eq. `muti-object`).
using Weights = std::array<double, 5>;

/// The default weights (the scenario format's example).
inline constexpr Weights kPaperWeights{0.2, 0.1, 0.3, 0.3, 0.1};

/// What h1 (eq. `NFZ`) counts: the waypoints strictly inside a no-fly zone
/// (the paper's rule), or those and every segment between two waypoints that
/// crosses a zone's interior (the strict rule of docs/bench.md: the paper's
/// text bans the UAV from NFZs, its h1 sees waypoints only).
enum class NoFlyRule { Waypoints, Segments };

/// One mission space with its terrain and threats.
struct Scenario {
  std::string name;
  std::string source_file;  ///< where it was read from ("" for built-in/generated)
  Rect bounds;
  std::shared_ptr<const Terrain> terrain;
  TerrainSource terrain_source;
  Vec2 start, goal;
  std::optional<double> start_z, goal_z;  ///< absolute heights when the file gives [x, y, z]
  std::vector<Site> radars, missiles;
  std::vector<Rect> no_fly_zones;
  double safe_height = 2.0;
  /// Δd of the mission range (eqs. `y_min`, `y_max`), in map units; unset = a
  /// tenth of the start-goal distance (docs/model.md).
  std::optional<double> range_margin;
  /// `"no_fly_rule"` (our extension, docs/formats.md); the paper's cost model only.
  NoFlyRule no_fly_rule = NoFlyRule::Waypoints;
  Weights weights = kPaperWeights;
  /// Set when the scenario asks for the SPSO cost model instead of the paper's.
  std::optional<SpsoSettings> spso;

  /// Start and goal as 3-D points (on the ground unless the file gave z).
  Vec3 start3() const { return {start.x, start.y, start_z ? *start_z : terrain->height(start.x, start.y)}; }
  Vec3 goal3() const { return {goal.x, goal.y, goal_z ? *goal_z : terrain->height(goal.x, goal.y)}; }
  /// Longest side of the mission space; the reference for scale-dependent settings.
  double extent() const { return std::max(bounds.x1 - bounds.x0, bounds.y1 - bounds.y0); }
};

}  // namespace evoprog
