// The path model and the paper's cost model with values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/path/frame.hpp"
#include "evoprog/path/mission.hpp"

namespace evoprog {
namespace {

/// A scenario on a grid terrain given by a height function, over [0,150] x [0,100].
std::shared_ptr<Scenario> grid_scenario(double (*h)(double, double), double spacing = 1.0) {
  auto s = std::make_shared<Scenario>();
  s->name = "test";
  s->bounds = {0, 150, 0, 100};
  const int cols = static_cast<int>(150 / spacing) + 1, rows = static_cast<int>(100 / spacing) + 1;
  std::vector<double> v(static_cast<std::size_t>(cols) * rows);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) v[static_cast<std::size_t>(j) * cols + i] = h(i * spacing, j * spacing);
  s->terrain = std::make_shared<Terrain>(0, 0, spacing, cols, rows, std::move(v));
  s->start = {0, 0};
  s->goal = {100, 70};
  return s;
}

double flat(double, double) { return 0.0; }
double tilted(double x, double y) { return 3.0 + 0.25 * x - 0.5 * y; }

TEST(Terrain, TiltedPlaneIsExactEverywhere) {
  auto s = grid_scenario(tilted, 2.0);
  for (double x : {0.0, 0.3, 7.7, 99.99, 149.0})
    for (double y : {0.0, 1.1, 50.5, 99.0}) EXPECT_NEAR(s->terrain->height(x, y), tilted(x, y), 1e-12) << x << "," << y;
}

TEST(Terrain, TwoTrianglesOfAKnownCell) {
  // Cell corners h00 = 1, h10 = 3, h01 = 5, h11 = 11 at spacing 2.
  Terrain t(0, 0, 2.0, 2, 2, {1, 3, 5, 11});
  // Below the diagonal (fu >= fv): plane through (0,0,1), (2,0,3), (2,2,11).
  EXPECT_DOUBLE_EQ(t.height(1.5, 0.5), 1 + 0.75 * 2 + 0.25 * 8);  // fu = .75, fv = .25 -> 4.5
  // Above the diagonal: plane through (0,0,1), (0,2,5), (2,2,11).
  EXPECT_DOUBLE_EQ(t.height(0.5, 1.5), 1 + 0.75 * 4 + 0.25 * 6);  // 5.5
  // On the diagonal both planes agree.
  EXPECT_DOUBLE_EQ(t.height(1, 1), 1 + 0.5 * 2 + 0.5 * 8);
  EXPECT_DOUBLE_EQ(t.height(2, 2), 11);
  EXPECT_DOUBLE_EQ(t.min_height(), 1);
  EXPECT_DOUBLE_EQ(t.max_height(), 11);
}

TEST(Frame, RoundTripsInEveryDirection) {
  const Vec2 s{10, 20};
  for (Vec2 g :
       {Vec2{50, 60}, Vec2{-30, 40}, Vec2{-5, -70}, Vec2{40, -10}, Vec2{10, 90}, Vec2{10, -50}, Vec2{-60, 20}}) {
    const Frame f = Frame::from_start_goal(s, g);
    const Vec2 gr = f.to_rotated(g.x, g.y);
    EXPECT_NEAR(gr.x, std::hypot(g.x - s.x, g.y - s.y), 1e-9);  // the goal lies on +X_R
    EXPECT_NEAR(gr.y, 0.0, 1e-9);
    for (Vec2 p : {Vec2{3, 4}, Vec2{-7, 2}, Vec2{0, 0}}) {
      const Vec2 w = f.to_world(p.x, p.y);
      const Vec2 back = f.to_rotated(w.x, w.y);
      EXPECT_NEAR(back.x, p.x, 1e-9);
      EXPECT_NEAR(back.y, p.y, 1e-9);
    }
    // Y_R is X_R turned 90° counter-clockwise.
    const Vec2 y1 = f.to_world(0, 1);
    EXPECT_NEAR((y1.x - s.x) * (g.x - s.x) + (y1.y - s.y) * (g.y - s.y), 0.0, 1e-9);
  }
  const Frame north = Frame::from_start_goal({0, 0}, {0, 5});
  EXPECT_NEAR(north.theta(), std::numbers::pi / 2, 1e-12);
  const Frame south = Frame::from_start_goal({0, 0}, {0, -5});
  EXPECT_NEAR(south.theta(), -std::numbers::pi / 2, 1e-12);
  const Frame west = Frame::from_start_goal({0, 0}, {-5, 0});
  EXPECT_NEAR(std::abs(west.theta()), std::numbers::pi, 1e-12);
}

/// Straight line from (x0,y0,z0) to (x1,y1,z1) with m points.
Path3 line(Vec3 a, Vec3 b, int m) {
  Path3 p(m);
  for (int k = 0; k < m; ++k) p.set(k, a + (static_cast<double>(k) / (m - 1)) * (b - a));
  return p;
}

TEST(PaperCost, StraightPathOverFlatGround) {
  auto s = grid_scenario(flat);
  s->start_z = 5.0;
  s->goal_z = 5.0;
  auto ms = std::make_shared<const Mission>(s);
  PaperCost cost(ms);
  const Path3 w = line({0, 0, 5}, {100, 70, 5}, 70);
  Evaluation e;
  cost.evaluate(line({0, 0, 5}, {100, 70, 5}, 16), w, e);
  EXPECT_NEAR(e.f.length, 1.0, 1e-12);
  // atan2(|a x b|, a . b) of parallel vectors: 0 up to rounding.
  EXPECT_NEAR(e.f.turning, 0.0, 1e-12);
  EXPECT_NEAR(e.f.altitude, 5.0 * 69 / 70, 1e-12);  // eq. flight_altitude: sum over i = 2..m of 5/m
  EXPECT_EQ(e.f.radar, 0.0);
  EXPECT_EQ(e.f.missile, 0.0);
  EXPECT_EQ(e.g.total(), 0.0);
  EXPECT_TRUE(e.success);
  EXPECT_NEAR(e.fitness, 0.2 * 1.0 + 0.1 * e.f.altitude + 0.1 * e.f.turning, 1e-12);
}

TEST(PaperCost, TurningAngleIsTheAngleToTheGoal) {
  // Eq. `turning_angle` at one interior waypoint w_2 = (50, 0): heading from
  // w_1 = (50 - 7 cos a, ∓7 sin a), goal (100, 0). The angle is a, to 1e-9 rad,
  // from 0 to π and on either side.
  auto s = grid_scenario(flat);
  auto ms = std::make_shared<const Mission>(s);
  PaperCost cost(ms);
  for (double a : {0.0, 1e-6, 0.3, std::numbers::pi / 4, 1.0, std::numbers::pi / 2, 2.0, 3.0, std::numbers::pi - 1e-6,
                   std::numbers::pi}) {
    for (double sign : {1.0, -1.0}) {
      Path3 w(3);
      w.set(0, {50 - 7 * std::cos(a), -7 * sign * std::sin(a), 5});
      w.set(1, {50, 0, 5});
      w.set(2, {100, 0, 5});
      Evaluation e;
      cost.evaluate(w, w, e);
      EXPECT_NEAR(e.f.turning, a, 1e-9) << "a = " << a << ", sign " << sign;
    }
  }
  // Degenerate: a zero-length heading turns by 0.
  Path3 w(3);
  w.set(0, {50, 0, 5});
  w.set(1, {50, 0, 5});
  w.set(2, {100, 0, 5});
  Evaluation e;
  cost.evaluate(w, w, e);
  EXPECT_EQ(e.f.turning, 0.0);
}

/// Flat ground, start (0, 50) and goal (100, 50) at height 5, one no-fly zone [40, 60] x [40, 60].
std::shared_ptr<Scenario> zone_scenario() {
  auto s = grid_scenario(flat);
  s->start_z = s->goal_z = 5.0;
  s->start = {0, 50};
  s->goal = {100, 50};
  s->no_fly_zones = {{40, 60, 40, 60}};
  return s;
}

TEST(PaperCost, NoFlyZoneCountsTheWaypointsInside) {
  auto s = zone_scenario();
  PaperCost cost(std::make_shared<const Mission>(s));
  // 101 points one unit apart along y = 50: x = 41..59 are strictly inside.
  const Path3 w = line({0, 50, 5}, {100, 50, 5}, 101);
  Evaluation e;
  cost.evaluate(line({0, 50, 5}, {100, 50, 5}, 5), w, e);
  EXPECT_EQ(e.g.no_fly, 19);
  EXPECT_EQ(e.no_fly_segments, 20);  // segments 40-41 .. 59-60 cross the interior
  EXPECT_FALSE(e.success);
}

TEST(PaperCost, StrictNoFlyRuleCountsTheSegmentsThatCutACorner) {
  // Four waypoints, none inside the zone [40, 60] x [40, 60], whose second
  // segment (x + y = 82) cuts its corner: the paper's h1 sees nothing, the
  // strict rule (scenario "no_fly_rule": "segments") counts the segment and
  // fails the path.
  auto s = zone_scenario();
  Path3 w(4);
  w.set(0, {0, 50, 5});
  w.set(1, {30, 52, 5});
  w.set(2, {52, 30, 5});
  w.set(3, {100, 50, 5});
  Evaluation paper, strict;
  PaperCost(std::make_shared<const Mission>(s)).evaluate(w, w, paper);
  s->no_fly_rule = NoFlyRule::Segments;
  PaperCost(std::make_shared<const Mission>(s)).evaluate(w, w, strict);
  EXPECT_EQ(paper.no_fly_segments, 1);
  EXPECT_EQ(strict.no_fly_segments, 1);
  EXPECT_EQ(paper.g.no_fly, 0);
  EXPECT_EQ(strict.g.no_fly, 1);
  EXPECT_FALSE(strict.success);
  // Everything else is the same evaluation.
  EXPECT_EQ(paper.fitness, strict.fitness);
  EXPECT_EQ(paper.g.climb, strict.g.climb);
  EXPECT_EQ(paper.g.range, strict.g.range);
  EXPECT_EQ(paper.success, is_success(paper.g));
  // A path that keeps clear of the zone is the same under both rules.
  const Path3 clear = line({0, 50, 5}, {100, 50, 5}, 2);
  s->no_fly_zones = {{40, 60, 55, 60}};
  Evaluation c;
  PaperCost(std::make_shared<const Mission>(s)).evaluate(clear, clear, c);
  EXPECT_EQ(c.g.no_fly, 0);
  EXPECT_EQ(c.no_fly_segments, 0);
}

TEST(PaperCost, MinimumHeightAllowsTakeOffAndLanding) {
  auto s = grid_scenario(flat);
  s->safe_height = 2;
  PaperCost cost(std::make_shared<const Mission>(s));
  const double total = std::hypot(100, 70);
  // Climb from the ground at a slope 0.3 (below the limit 0.42) to the safe height, cruise, descend at 0.3.
  Path3 w;
  const int m = 200;
  for (int k = 0; k < m; ++k) {
    const double s_along = total * k / (m - 1);
    const double z = std::min({2.5, s_along * 0.3, (total - s_along) * 0.3});
    w.push_back({100 * s_along / total, 70 * s_along / total, z});
  }
  Evaluation e;
  cost.evaluate(line({0, 0, 0}, {100, 70, 0}, 4), w, e);
  EXPECT_EQ(e.g.climb, 0.0);
  EXPECT_EQ(e.g.glide, 0.0);
  EXPECT_EQ(e.g.min_height, 0.0) << "a climb at the allowed slope is not a violation";
  // The same path flown on the ground violates g3 by the full safe height.
  Path3 ground = line({0, 0, 0}, {100, 70, 0}, m);
  cost.evaluate(line({0, 0, 0}, {100, 70, 0}, 4), ground, e);
  EXPECT_NEAR(e.g.min_height, 2.0, 1e-12);
  EXPECT_FALSE(e.success);
}

TEST(PaperCost, ClimbAndGlideLimits) {
  auto s = grid_scenario(flat);
  s->safe_height = 0;
  PaperCost cost(std::make_shared<const Mission>(s));
  // One segment of slope 1 (45°) from z = 0: climb limit α(0) = 0.4211, so g1 = 1 - 0.4211.
  Path3 w;
  w.push_back({0, 0, 0});
  w.push_back({10, 0, 10});
  w.push_back({100, 70, 10});
  Evaluation e;
  cost.evaluate(line({0, 0, 0}, {100, 70, 0}, 3), w, e);
  EXPECT_NEAR(e.g.climb, 1.0 - climb_limit(0.0), 1e-12);
  EXPECT_NEAR(climb_limit(0.0), 0.4211, 1e-15);
  EXPECT_NEAR(glide_limit(0.0), -0.3257, 1e-15);
}

double wall(double x, double) { return (x > 45 && x < 50) ? 30.0 : 0.0; }

TEST(PaperCost, TerrainMasksTheRadar) {
  // A radar at x = 35 looks east; a UAV at x = 55 behind a 30-high wall at x = 45..50 is hidden.
  for (bool with_wall : {false, true}) {
    auto s = grid_scenario(with_wall ? wall : flat);
    s->start = {0, 50};
    s->goal = {140, 50};
    s->radars = {{{35, 50}, 30}};
    PaperCost cost(std::make_shared<const Mission>(s));
    Path3 w = line({52, 50, 3}, {60, 50, 3}, 9);
    Evaluation e;
    cost.evaluate(line({52, 50, 3}, {60, 50, 3}, 3), w, e);
    if (with_wall)
      EXPECT_EQ(e.f.radar, 0.0);
    else
      EXPECT_GT(e.f.radar, 0.5);
  }
}

TEST(PaperCost, MissileProbabilityFollowsTheFormula) {
  auto s = grid_scenario(flat);
  s->start = {0, 50};
  s->goal = {140, 50};
  s->missiles = {{{50, 50}, 10}};
  PaperCost cost(std::make_shared<const Mission>(s));
  Path3 w;
  w.push_back({0, 50, 0});
  w.push_back({50, 55, 0});  // d = 5: R⁴/(R⁴+d⁴) = 10000/10625
  w.push_back({140, 50, 0});
  Evaluation e;
  cost.evaluate(w, w, e);
  EXPECT_NEAR(e.f.missile, 10000.0 / 10625.0, 1e-12);
}

TEST(Success, AtMostOneViolationOfAtMostATenth) {
  Constraints g;
  EXPECT_TRUE(is_success(g));
  g.min_height = 0.1;
  EXPECT_TRUE(is_success(g));
  g.min_height = 0.11;
  EXPECT_FALSE(is_success(g));
  g.min_height = 0.05;
  g.climb = 0.05;
  EXPECT_FALSE(is_success(g));
  Constraints h;
  h.no_fly = 1;
  EXPECT_FALSE(is_success(h));
}

TEST(Mission, RangeCoversThreatsBesideTheSegment) {
  auto s = grid_scenario(flat);
  s->start = {0, 50};
  s->goal = {100, 50};
  s->radars = {{{50, 70}, 5}};           // y_R from 15 to 25
  s->missiles = {{{50, 40}, 4}};         // y_R from -14 to -6
  s->no_fly_zones = {{140, 145, 0, 5}};  // beyond the goal: ignored
  Mission m(s);
  EXPECT_NEAR(m.y_max(), 25 + m.margin(), 1e-9);
  EXPECT_NEAR(m.y_min(), -14 - m.margin(), 1e-9);
  EXPECT_NEAR(m.margin(), 10.0, 1e-12);
  EXPECT_NEAR(m.unit(), 1.0, 1e-12);
}

}  // namespace
}  // namespace evoprog
