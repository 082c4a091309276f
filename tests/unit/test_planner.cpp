// The planner pipeline and the genome: determinism, contracts, properties.
#include <gtest/gtest.h>

#include <cmath>

#include "evoprog/core/error.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const PaperCost> cost_of(const Scenario& s) {
  return std::make_shared<const PaperCost>(std::make_shared<const Mission>(std::make_shared<const Scenario>(s)));
}

TEST(Planner, SameSeedSamePlan) {
  auto cost = cost_of(default_scenario());
  const PlannerSpec spec = find_planner("ga").spec;
  Planner a(spec, cost, 42), b(spec, cost, 42), c(spec, cost, 43);
  a.run();
  b.run();
  c.run();
  EXPECT_EQ(a.best().genes, b.best().genes);
  EXPECT_EQ(a.evaluations(), b.evaluations());
  EXPECT_NE(a.best().genes, c.best().genes);
  EXPECT_EQ(a.generation(), 100);
  EXPECT_EQ(a.status(), PlanStatus::Generations);
}

TEST(Planner, ExtraStopConditions) {
  auto cost = cost_of(default_scenario());
  Planner p(find_planner("ga").spec, cost, 1);
  p.run({.max_generations = 7});
  EXPECT_EQ(p.generation(), 7);
  Planner q(find_planner("ga").spec, cost, 1);
  q.run({.max_evaluations = 500});
  EXPECT_GE(q.evaluations(), 500);
  EXPECT_EQ(q.status(), PlanStatus::Evaluations);
}

/// Property: over random presets and seeds, the GA's best path is finite, starts
/// at the start, ends at the goal, and its control points lie in the search box.
TEST(Planner, PathsAreFiniteAndKeepStartAndGoal) {
  PlannerSpec spec = find_planner("ga").spec;
  spec.end_param = 0;  // 20 generations
  spec.individuals = 2;
  Rng pick(7);
  const auto& all = presets();
  for (int trial = 0; trial < 12; ++trial) {
    const auto& preset = all[pick.below(all.size())];
    const Scenario s = generate_preset(preset.name, pick.below(1000));
    auto cost = cost_of(s);
    for (SmootherKind k :
         {SmootherKind::Bezier, SmootherKind::BSpline, SmootherKind::Rts, SmootherKind::TangentCircle}) {
      spec.smoother = k;
      Planner p(spec, cost, trial);
      p.run();
      Path3 ctrl, w;
      p.best_path(ctrl, w);
      ASSERT_EQ(static_cast<int>(w.size()), p.problem().layout().m);
      for (std::size_t i = 0; i < w.size(); ++i)
        ASSERT_TRUE(std::isfinite(w.x[i]) && std::isfinite(w.y[i]) && std::isfinite(w.z[i])) << preset.name;
      EXPECT_NEAR(w.x.front(), s.start.x, 1e-9);
      EXPECT_NEAR(w.y.front(), s.start.y, 1e-9);
      EXPECT_NEAR(w.x.back(), s.goal.x, 1e-9);
      EXPECT_NEAR(w.y.back(), s.goal.y, 1e-9);
      const Layout& L = p.problem().layout();
      for (int g = 0; g < L.genes(); ++g) {
        EXPECT_GE(p.best().genes[g], L.lo[g]);
        EXPECT_LE(p.best().genes[g], L.hi[g]);
      }
      // Control points are monotone along X_R (section II.B).
      for (int i = 1; i < L.n; ++i) EXPECT_LE(p.best().genes[3 * (i - 1)], p.best().genes[3 * i]);
      EXPECT_TRUE(std::isfinite(p.best().eval.fitness));
      // Where h2 says the control points are in the mission range, they are.
      if (p.best().eval.g.range == 0) {
        const Mission& ms = p.problem().mission();
        for (std::size_t i = 1; i + 1 < ctrl.size(); ++i) {
          const Vec2 r = ms.frame().to_rotated(ctrl.x[i], ctrl.y[i]);
          EXPECT_GE(r.y, ms.y_min() - 1e-9);
          EXPECT_LE(r.y, ms.y_max() + 1e-9);
          EXPECT_TRUE(s.bounds.contains(ctrl.x[i], ctrl.y[i]));
        }
      }
    }
  }
}

TEST(Planner, ControlPointRuleFollowsTheMissionScale) {
  PlannerSpec s;
  EXPECT_EQ(control_point_count(s, 122.07), 14);  // the paper's mission: floor(122/10) + 2
  s.control_points = ControlPointRule::Per5;
  EXPECT_EQ(control_point_count(s, 122.07), 26);
  s.control_points = ControlPointRule::Per1;
  EXPECT_EQ(control_point_count(s, 122.07), 124);
}

TEST(Genome, StringAndHexRoundTrip) {
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t g = rng.next();
    EXPECT_EQ(parse_genome(genome_to_string(g)), g);
    EXPECT_EQ(parse_genome(genome_to_hex(g)), g);
    EXPECT_EQ(encode(decode(g)), g);
    EXPECT_EQ(decode(encode(decode(g))), decode(g));
  }
  // Bit 0 is the first character; "10" in bits 0-1 is #CP = 2 (per 2).
  const std::uint64_t g = parse_genome("10" + std::string(62, '0'));
  EXPECT_EQ(decode(g).control_points, ControlPointRule::Per2);
  EXPECT_EQ(genome_to_hex(g), "0x8000000000000000");
}

TEST(Genome, BadTextIsAClearError) {
  for (const std::string& bad :
       std::vector<std::string>{"", "0x", "0xZZ", "0x11112222333344445", "0101", std::string(63, '0') + "2"}) {
    try {
      parse_genome(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("genome"), std::string::npos);
    }
  }
}

TEST(Registry, UnknownPlannerListsTheKnownOnes) {
  try {
    find_planner("nope");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("ga"), std::string::npos);
  }
  EXPECT_TRUE(encodable(find_planner("ga").spec));
}

}  // namespace
}  // namespace evoprog

namespace evoprog {
namespace {

/// The named planners' genomes are published; they must never change meaning.
TEST(Registry, GoldenGenomes) {
  const std::vector<std::pair<std::string, std::string>> golden = {
      {"ga", "0x0620850534000000"},   {"cipso", "0x0620056234000000"}, {"cipde", "0x062004c334000000"},
      {"mwps", "0x0620058bb4001000"}, {"hsgwo", "0x062004a6c4000000"},
  };
  for (const auto& [name, hex] : golden) {
    const PlannerSpec& s = find_planner(name).spec;
    EXPECT_EQ(genome_to_hex(encode(s)), hex) << name;
    EXPECT_EQ(decode(parse_genome(hex)), s) << name;
  }
  EXPECT_FALSE(encodable(find_planner("jade").spec));
  EXPECT_THROW(encode(find_planner("jade").spec), ConfigError);
}

}  // namespace
}  // namespace evoprog
