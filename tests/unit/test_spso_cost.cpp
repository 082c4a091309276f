// The SPSO cost model (src/evaluation/spso_cost.cpp; docs/spso.md): golden
// values, the benchmark's straight line and lower bound, the scenario field,
// and the polyline smoother with the fixed waypoint count through Problem.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "evoprog/api/plan.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/spso_cost.hpp"
#include "evoprog/planner/problem.hpp"
#include "evoprog/scenario/io.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const Scenario> scenario_1() {
  static auto s = std::make_shared<const Scenario>(load_scenario(EVOPROG_SOURCE_DIR "/data/spso/scenario-1.json"));
  return s;
}

std::shared_ptr<const CostModel> scenario_1_cost() {
  return make_cost_model(std::make_shared<const Mission>(scenario_1()));
}

// A flat scenario (ground 10 everywhere) with one threat at (55, 60), R = 5,
// and two free waypoints.
std::shared_ptr<const Scenario> flat_scenario() {
  auto s = std::make_shared<Scenario>();
  s->name = "flat";
  s->bounds = {1, 101, 1, 101};
  s->terrain = std::make_shared<Terrain>(1.0, 1.0, 1.0, 101, 101, std::vector<double>(101 * 101, 10.0));
  s->start = {10, 10};
  s->goal = {90, 10};
  s->start_z = 160;
  s->goal_z = 160;
  SpsoSettings sp;
  sp.threats = {{{55, 60}, 5}};
  sp.waypoints = 2;
  s->spso = sp;
  return s;
}

Path3 path_of(std::initializer_list<Vec3> pts) {
  Path3 p;
  for (Vec3 v : pts) p.push_back(v);
  return p;
}

TEST(SpsoCost, FactoryChoosesItFromTheScenario) {
  const auto cost = scenario_1_cost();
  EXPECT_EQ(cost->name(), "spso");
  EXPECT_EQ(cost->required_smoother(), SmootherKind::Polyline);
  EXPECT_EQ(cost->fixed_control_points(), 10);
}

TEST(SpsoCost, HandMadePathScoresAsComputedByHand) {
  // Points (ground 10, so h = z - 10): P0 (10,10,160), P1 (40,50,170) h 160,
  // P2 (70,50,130) h 120, P3 (90,10,160).
  // J1 = sqrt(30²+40²+10²) + sqrt(30²+0²+40²) + sqrt(20²+40²+30²)
  //    = 50.990195 + 50 + 53.851648 = 154.841843.
  // J2: the threat (55,60), R 5: inner R+1 = 6, outer R+11 = 16. Segment P1-P2
  //    (y = 50) passes at d = 10: 16 - 10 = 6; P0-P1 and P2-P3 are nearest at
  //    their ends (40,50), (70,50): d = sqrt(15²+10²) = 18.03 > 16: 0. J2 = 6.
  // J3 = |160-150| + |120-150| = 40.
  // J4: turns: (30,40)->(30,0) acos(0.6) = 53.130102°; (30,0)->(20,-40)
  //    acos(0.447214) = 63.434949°, both > 45. Climb angles: atan(10/50) =
  //    11.309932°, atan(-40/30) = -53.130102°, atan(30/44.72136) = 33.854515°;
  //    changes 64.440035° and 86.984617°, both > 45.
  //    J4 = 53.130102 + 63.434949 + 64.440035 + 86.984617 = 267.989703.
  // cost = 5·154.841843 + 6 + 10·40 + 267.989703 = 1448.198919.
  const SpsoCost cost(std::make_shared<const Mission>(flat_scenario()));
  const Path3 p = path_of({{10, 10, 160}, {40, 50, 170}, {70, 50, 130}, {90, 10, 160}});
  Evaluation e;
  cost.evaluate(p, p, e);
  EXPECT_NEAR(e.f.length, 154.841843, 1e-5);
  EXPECT_NEAR(e.f.radar, 6.0, 1e-9);
  EXPECT_NEAR(e.f.altitude, 40.0, 1e-9);
  EXPECT_NEAR(e.f.turning, 267.989703, 1e-5);
  EXPECT_NEAR(e.fitness, 1448.198919, 1e-5);
  EXPECT_TRUE(e.success);
  EXPECT_EQ(e.g.total(), 0.0);
}

TEST(SpsoCost, InfiniteTermsBecomeViolations) {
  const SpsoCost cost(std::make_shared<const Mission>(flat_scenario()));
  // P1-P2 at y = 57 passes 3 from the threat's centre: inside R + 1 = 6 by 3.
  // P2 is 50 above the ground: 50 under the allowed 100.
  const Path3 p = path_of({{10, 10, 160}, {40, 57, 170}, {70, 57, 60}, {90, 10, 160}});
  Evaluation e;
  cost.evaluate(p, p, e);
  EXPECT_FALSE(e.success);
  EXPECT_NEAR(e.g.no_fly, 3.0, 1e-9);
  EXPECT_NEAR(e.g.min_height, 50.0, 1e-9);
  EXPECT_EQ(e.no_fly_segments, 1);
  // The infinite pair stays at its limit, the danger distance 10; the other two
  // segments end at (40,57) and (70,57), sqrt(15² + 3²) = 15.297 from the
  // centre: 16 - 15.297 each.
  EXPECT_NEAR(e.f.radar, 10.0 + 2 * (16.0 - std::sqrt(234.0)), 1e-9);
  EXPECT_TRUE(std::isfinite(e.fitness));
}

TEST(SpsoCost, StraightLineOfScenario1IsInfeasible) {
  const auto cost = scenario_1_cost();
  const auto* spso = dynamic_cast<const SpsoCost*>(cost.get());
  ASSERT_NE(spso, nullptr);
  const Mission& ms = cost->mission();
  Path3 p;
  for (int i = 0; i <= 11; ++i) {
    const double t = i / 11.0;
    const double x = ms.start().x + t * (ms.goal().x - ms.start().x),
                 y = ms.start().y + t * (ms.goal().y - ms.start().y);
    p.push_back({x, y, i == 0 ? ms.start().z : i == 11 ? ms.goal().z : spso->ground(x, y) + 150});
  }
  Evaluation e;
  cost->evaluate(p, p, e);
  EXPECT_FALSE(e.success);
  // It passes within 65 of the third threat (500, 350), whose R + 1 is 81.
  EXPECT_GT(e.g.no_fly, 81.0 - 65.5);
  EXPECT_EQ(e.g.min_height, 0.0);
}

TEST(SpsoCost, Scenario1EndpointsAre150AboveTheGround) {
  const auto cost = scenario_1_cost();
  const auto* spso = dynamic_cast<const SpsoCost*>(cost.get());
  const Mission& ms = cost->mission();
  EXPECT_NEAR(ms.start().z - spso->ground(200, 100), 150.0, 1e-4);
  EXPECT_NEAR(ms.goal().z - spso->ground(800, 800), 150.0, 1e-4);
  // The spec's lower bound: 5 x the 3-D start-goal distance.
  EXPECT_NEAR(5 * norm(ms.goal() - ms.start()), 4616.65, 0.01);
}

TEST(SpsoCost, FeasiblePathsNeverCostLessThanTheLowerBound) {
  const auto cost = scenario_1_cost();
  const Problem problem(cost, 3, SmootherKind::Bezier);  // the model fixes n = 10 and the polyline
  ASSERT_EQ(problem.layout().n, 10);
  ASSERT_EQ(problem.layout().m, 12);
  ASSERT_EQ(problem.smoother().kind(), SmootherKind::Polyline);
  Rng rng(7);
  Problem::Workspace ws;
  Evaluation e;
  std::vector<double> g(problem.layout().genes());
  int feasible = 0;
  for (int k = 0; k < 20000; ++k) {
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = rng.uniform(problem.layout().lo[i], problem.layout().hi[i]);
    problem.canonicalize(g);
    problem.evaluate(g, ws, e);
    if (!e.success) continue;
    ++feasible;
    EXPECT_GE(e.fitness, 4616.65);
  }
  // And a planned path: the on-board GA on scenario 1.
  PlannerChoice c;
  const PlanResult r = plan(resolve_planner(c), cost, "spso", 3, {});
  if (r.eval.success) {
    ++feasible;
    EXPECT_GE(r.eval.fitness, 4616.65);
  }
  EXPECT_GT(feasible, 0);
}

TEST(SpsoCost, ScenarioFieldIsValidated) {
  nlohmann::json j = nlohmann::json::parse(R"({"format": 1, "bounds": {"x": [0, 10], "y": [0, 10]},
    "terrain": {"kind": "grid", "origin": [0, 0], "spacing": 10, "cols": 2, "rows": 2, "heights": [0, 0, 0, 0]},
    "start": [1, 1], "goal": [9, 9], "cost_model": {"kind": "spso", "threats": [], "waypoints": 0}})");
  try {
    scenario_from_json(j, "s.json", "");
    FAIL() << "accepted waypoints 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: cost_model.waypoints"), std::string::npos) << e.what();
  }
  j["cost_model"] = {{"kind", "nope"}};
  EXPECT_THROW(scenario_from_json(j, "s.json", ""), InputError);
  j["cost_model"] = {{"kind", "spso"}};
  EXPECT_THROW(scenario_from_json(j, "s.json", ""), InputError);  // threats are required
  j["cost_model"] = {{"kind", "spso"}, {"threats", nlohmann::json::array()}, {"height", {100, 200}}};
  const Scenario s = scenario_from_json(j, "s.json", "");
  ASSERT_TRUE(s.spso.has_value());
  EXPECT_EQ(s.spso->h_ref, 150);
  // Written back and read again: the same settings.
  const Scenario t = scenario_from_json(scenario_to_json(s), "t.json", "");
  ASSERT_TRUE(t.spso.has_value());
  EXPECT_EQ(t.spso->waypoints, s.spso->waypoints);
  EXPECT_EQ(t.spso->weights, s.spso->weights);
  // The strict no-fly rule is the paper's cost model's: refused with SPSO's.
  j["no_fly_rule"] = "segments";
  try {
    scenario_from_json(j, "s.json", "");
    FAIL() << "accepted no_fly_rule with the SPSO cost model";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: no_fly_rule"), std::string::npos) << e.what();
  }
}

TEST(SpsoCost, PixelTerrainKeepsTheStoredRowOrder) {
  const Scenario& s = *scenario_1();
  EXPECT_EQ(s.terrain->x0(), 1.0);
  EXPECT_EQ(s.terrain->cols(), 1045);
  EXPECT_EQ(s.terrain->rows(), 879);
  // Row 100, column 200 of the file (the start's pixel).
  EXPECT_NEAR(s.terrain->height(200, 100), 216.926117, 1e-4);
}

TEST(PolylineSmoother, WaypointsAreThePoints) {
  const auto sm = make_smoother(SmootherKind::Polyline, 4, 4);
  const Path3 p = path_of({{0, 0, 0}, {1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  Path3 out;
  sm->smooth(p, out);
  EXPECT_EQ(out.x, p.x);
  EXPECT_EQ(out.y, p.y);
  EXPECT_EQ(out.z, p.z);
  EXPECT_THROW(make_smoother(SmootherKind::Polyline, 4, 10), ConfigError);
}

}  // namespace
}  // namespace evoprog
