// Model time (docs/programmer.md "Time"): an evaluation costs its problem's
// reference time, which counts the smoother and the threats, plus the
// path-dependent work it reports; the operators' work is counted in ModelWork
// at rates that depend on the planner's operators; model time is exactly the
// sum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/path_planner.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/search/problem.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const CostModel> cost_of(Scenario s) {
  return make_cost_model(std::make_shared<const Mission>(std::make_shared<const Scenario>(std::move(s))));
}

TEST(ModelTime, AnEvaluationCostsItsSmootherAndCostModel) {
  const auto cost = cost_of(default_scenario());
  const Problem bspline(cost, 60, SmootherKind::BSpline), bezier(cost, 60, SmootherKind::Bezier);
  const Layout& L = bspline.layout();
  EXPECT_DOUBLE_EQ(bspline.reference_evaluation_s(), kEvaluationOverheadS + kDecodeSPerControlPoint * L.n +
                                                         reference_smooth_s(SmootherKind::BSpline, L.n + 2, L.m) +
                                                         cost->reference_evaluation_s(L.m));
  // The Bezier curve applies a dense m × N matrix: dearer than the B-spline's
  // four terms per waypoint, and more so the more control points.
  EXPECT_GT(bezier.reference_evaluation_s(), 1.5 * bspline.reference_evaluation_s());
  const Problem small_bezier(cost, 10, SmootherKind::Bezier), small_bspline(cost, 10, SmootherKind::BSpline);
  EXPECT_LT(small_bezier.reference_evaluation_s() / small_bspline.reference_evaluation_s(),
            bezier.reference_evaluation_s() / bspline.reference_evaluation_s());
  EXPECT_EQ(reference_smooth_s(SmootherKind::Polyline, 12, 12), 0);
}

TEST(ModelTime, ThreatsCostTime) {
  Scenario open = default_scenario();
  open.radars.clear();
  open.missiles.clear();
  open.no_fly_zones.clear();
  const auto with = cost_of(default_scenario()), without = cost_of(open);
  EXPECT_GT(with->reference_evaluation_s(70), without->reference_evaluation_s(70));
  EXPECT_DOUBLE_EQ(without->reference_evaluation_s(70), 70 * 4.23e-9);
}

TEST(ModelTime, APathThroughThreatsCostsMoreThanOneAroundThem) {
  // Evaluation::work: the waypoints tested against a threat and the radar
  // terms computed depend on where the path flies.
  Scenario sc = default_scenario();
  sc.missiles.clear();
  sc.no_fly_zones.clear();
  sc.radars.resize(1);
  const Site radar = sc.radars[0];
  const auto cost = cost_of(sc);
  const Terrain& ground = cost->mission().terrain();
  const auto straight = [&](double y, Path3& p) {  // across the site's disc, at the safe height
    p.resize(40);
    for (int k = 0; k < 40; ++k) {
      const double x = radar.center.x - radar.radius + k * radar.radius / 19.5;
      p.set(k, {x, y, ground.height(x, y) + sc.safe_height});
    }
  };
  Path3 through, around;
  straight(radar.center.y, through);
  straight(radar.center.y + 3 * radar.radius, around);
  Evaluation in, out;
  cost->evaluate(through, through, in);
  cost->evaluate(around, around, out);
  EXPECT_GT(in.work.threat_pairs, 30);
  EXPECT_GT(in.work.radar_terms, 0);
  EXPECT_EQ(out.work.threat_pairs, 0);
  EXPECT_EQ(out.work.radar_terms, 0);
  EXPECT_GT(cost->reference_work_s(in.work), 0);
  EXPECT_EQ(cost->reference_work_s(out.work), 0);
}

TEST(ModelTime, AnIndividualCostsWhatItsOperatorsDo) {
  // reference_individual_s: the table of src/planner/model_rates.cpp.
  const PlannerSpec ga = find_planner("ga").spec;
  PlannerSpec pso = ga, nds = ga;
  pso.exploit = ExploitKind::Pso;
  nds.sort = SortKind::NonDominated;
  EXPECT_GT(reference_individual_s(pso, 42), reference_individual_s(ga, 42));
  EXPECT_GT(reference_individual_s(ga, 189), 2 * reference_individual_s(ga, 42));  // more genes, more work
  // The non-dominated sort's fronts take O(N log N) (its work per individual
  // grew with the population while they were Deb's O(N^2)); roulette's still grows.
  PlannerSpec big = nds;
  big.individuals = 5;  // 200
  EXPECT_DOUBLE_EQ(reference_individual_s(big, 42), reference_individual_s(nds, 42));
  PlannerSpec wheel = ga, big_wheel = ga;
  wheel.selection = big_wheel.selection = SelectionKind::Roulette;
  big_wheel.individuals = 5;
  EXPECT_GT(reference_individual_s(big_wheel, 42), reference_individual_s(wheel, 42));
  EXPECT_GT(reference_individual_s(nds, 42), reference_individual_s(ga, 42));
}

TEST(ModelTime, ARunLimitHoldsOnTheRunsClock) {
  // StopCondition::seconds_hold (EP's run limit): a generation that the mean
  // generation so far says would end past the bound is not started. The GA's
  // generations cost about 0.5 ms of model time; without it the run ends at
  // the first generation boundary past the bound, as a running-time criterion.
  const auto cost = cost_of(default_scenario());
  const PlannerSpec ga = find_planner("ga").spec;
  const double limit = 0.004;
  double latest = 0, latest_classic = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Planner p(ga, cost, seed, ClockKind::Model, EndingOverride{EndKind::Generations, 100000, 0});
    p.run({.max_seconds = limit, .seconds_hold = true});
    EXPECT_EQ(p.status(), PlanStatus::Time) << seed;
    EXPECT_LE(p.model_time_s(), limit) << seed;
    latest = std::max(latest, p.model_time_s());
    Planner q(ga, cost, seed, ClockKind::Model, EndingOverride{EndKind::Generations, 100000, 0});
    q.run({.max_seconds = limit});
    EXPECT_GE(q.model_time_s(), limit) << seed;
    latest_classic = std::max(latest_classic, q.model_time_s());
  }
  // Not stopped early either: the latest run ends within 0.5 ms of the bound.
  EXPECT_GT(latest, limit - 0.0005);
  EXPECT_GT(latest_classic, limit);
  // EP's run limit holds; tighter() keeps the flag of the bound it takes.
  EXPECT_TRUE(run_limit(ProgrammerOptions{}).seconds_hold);
  EXPECT_TRUE(tighter({.max_seconds = 0.02, .seconds_hold = true}, {.max_seconds = 0.05}).seconds_hold);
  EXPECT_FALSE(tighter({.max_seconds = 0.02, .seconds_hold = true}, {.max_seconds = 0.01}).seconds_hold);
}

TEST(ModelTime, IsTheEvaluationsAndTheCountedWork) {
  const auto cost = cost_of(default_scenario());
  PlannerSpec spec = find_planner("ga").spec;
  spec.antibody = 2;          // pairwise distances
  spec.forbid_clones = true;  // pairwise comparisons
  spec.injection = 1;         // heuristic individuals every generation
  Planner p(spec, cost, 3, ClockKind::Model, EndingOverride{EndKind::Generations, 4, 0});
  p.run();
  const ModelWork& w = p.model_work();
  const double size = population_size(spec), genes = p.problem().layout().genes();
  EXPECT_DOUBLE_EQ(w.individuals, 4 * size);
  EXPECT_DOUBLE_EQ(w.clone_pairs, 4 * size * (size - 1) / 2);
  // The antibody: every pair, and (when a genotype dominates) the rest to it;
  // each distance reads from one gene to all of them (genes_near).
  EXPECT_GE(w.antibody_pairs, 4 * size * (size - 1) / 2);
  EXPECT_LE(w.antibody_pairs, 4 * (size * (size - 1) / 2 + size - 1));
  EXPECT_GE(w.pair_genes, w.antibody_pairs);
  EXPECT_LT(w.pair_genes, w.antibody_pairs * genes);
  EXPECT_GT(w.heuristic_genes, size * genes);  // the initial population and the injections
  EXPECT_DOUBLE_EQ(w.individual_s, reference_individual_s(spec, static_cast<int>(genes)));
  // The injection ranks the population again every generation.
  EXPECT_DOUBLE_EQ(w.ranked, 4 * size);
  EXPECT_DOUBLE_EQ(w.rank_s, reference_rank_s(spec, static_cast<int>(genes)));
  EXPECT_GT(p.path_work().threat_pairs, 0);  // the default scenario's threats
  EXPECT_DOUBLE_EQ(p.evaluation_model_s(), static_cast<double>(p.evaluations()) * p.problem().reference_evaluation_s() +
                                               p.problem().reference_work_s(p.path_work()));
  EXPECT_DOUBLE_EQ(p.model_time_s(), p.evaluation_model_s() + w.reference_s());
  EXPECT_EQ(w.repair.genes, 0);  // no Rpar, no repair work
}

TEST(ModelTime, CountsTheRanksBeyondEachGenerationsOwn) {
  // Every generation ranks each population once for its own selection
  // (reference_individual_s); injection and PFIH rank it again, and ring
  // migration ranks every population once more (not twice: a population has
  // not changed between giving its migrants and receiving). The non-dominated
  // sort's rank costs more than the penalty sort's.
  const auto cost = cost_of(default_scenario());
  PlannerSpec spec = find_planner("ga").spec;
  const int generations = 5;
  const auto ranked = [&](const PlannerSpec& s) {
    Planner p(s, cost, 3, ClockKind::Model, EndingOverride{EndKind::Generations, generations, 0});
    p.run();
    EXPECT_EQ(p.generation(), generations);
    return p.model_work().ranked;
  };
  const double size = population_size(spec);
  EXPECT_DOUBLE_EQ(ranked(spec), 0);
  PlannerSpec both = spec;
  both.injection = 2;
  both.pfih = 3;
  EXPECT_DOUBLE_EQ(ranked(both), 2 * generations * size);
  PlannerSpec islands = spec;
  islands.populations = 2;  // 5 populations
  islands.migration = 2;    // every generation
  EXPECT_DOUBLE_EQ(ranked(islands), generations * 5 * size);
  PlannerSpec nd = spec;
  nd.sort = SortKind::NonDominated;
  const int genes = 3 * 14;
  EXPECT_GT(reference_rank_s(nd, genes), reference_rank_s(spec, genes));
  EXPECT_GT(reference_rank_s(spec, genes), 0);
}

TEST(ModelTime, CountsTheRepairsOwnWork) {
  // Each repair scans the control points of an infeasible child (3n genes)
  // and copies its trials (3n genes each), moving or redrawing the violating
  // points: greedy one trial per point, random kRandomTries trials of all of
  // them, heuristic one trial with three passes. Priced in ModelWork.
  const auto cost = cost_of(default_scenario());
  double genes_per_move[4] = {};
  for (auto kind : {RepairKind::Greedy, RepairKind::Random, RepairKind::Heuristic}) {
    PlannerSpec spec = find_planner("ga").spec;
    spec.repair = kind;
    Planner p(spec, cost, 3, ClockKind::Model, EndingOverride{EndKind::Generations, 5, 0});
    p.run();
    const ModelWork& w = p.model_work();
    const double genes = p.problem().layout().genes();
    ASSERT_GT(w.repair.moves, 0) << static_cast<int>(kind);
    // Whole scans and trials: a multiple of the genes.
    EXPECT_DOUBLE_EQ(std::fmod(w.repair.genes, genes), 0) << static_cast<int>(kind);
    EXPECT_DOUBLE_EQ(w.repair_s(),
                     w.repair.genes * kModelSecondsPerRepairGene + w.repair.moves * kModelSecondsPerRepairMove);
    EXPECT_DOUBLE_EQ(p.model_time_s(), p.evaluation_model_s() + w.reference_s());
    genes_per_move[static_cast<int>(kind)] = w.repair.genes / w.repair.moves;
  }
  // Greedy copies the genes once per moved point, heuristic once for three
  // passes over all of them: greedy's trials cost more genes per move.
  EXPECT_GT(genes_per_move[1], genes_per_move[3]);
}

}  // namespace
}  // namespace evoprog
