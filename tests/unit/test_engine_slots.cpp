// Tests of the genome's ending-criterion and "other operators" slots in the
// planner engine (src/planner/engine.cpp, src/operators/*; docs/operators-other.md):
// every value of every slot changes what the planner does on a fixed scenario
// and seed, plus the engine's contract (determinism, population sizes, finite
// genes, statuses).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/operators/init.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/scenario/generator.hpp"
// The operators themselves (library-internal declarations).
#include "../../src/operators/other_operators.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const CostModel> default_cost() {
  static const auto cost = [] {
    auto sc = std::make_shared<const Scenario>(default_scenario());
    auto ms = std::make_shared<const Mission>(sc);
    return std::make_shared<const PaperCost>(ms);
  }();
  return cost;
}

/// The paper's cost on the default scenario with every path counted a success:
/// small planners rarely reach the paper's success rule in a few generations,
/// and the goal-achievement (Case1) and similar-to-a-solved-population (Case2)
/// slots only act on successes.
class AllSuccessCost final : public CostModel {
 public:
  explicit AllSuccessCost(std::shared_ptr<const PaperCost> inner) : inner_(std::move(inner)) {}
  std::string_view name() const override { return "all-success"; }
  void evaluate(const Path3& control, const Path3& waypoints, Evaluation& out) const override {
    inner_->evaluate(control, waypoints, out);
    out.success = true;
  }
  const Mission& mission() const override { return inner_->mission(); }

 private:
  std::shared_ptr<const PaperCost> inner_;
};

std::shared_ptr<const CostModel> easy_cost() {
  static const auto cost = [] {
    auto sc = std::make_shared<const Scenario>(default_scenario());
    auto ms = std::make_shared<const Mission>(sc);
    return std::make_shared<const AllSuccessCost>(std::make_shared<const PaperCost>(ms));
  }();
  return cost;
}

/// What a run leaves behind, compared between slot values.
struct Outcome {
  std::vector<double> genes;  ///< the best path's, then every final individual's

  long evaluations = 0;
  int generation = 0;
  PlanStatus status = PlanStatus::Running;
  friend bool operator==(const Outcome&, const Outcome&) = default;
};

Outcome run(const PlannerSpec& s, std::uint64_t seed = 7, std::shared_ptr<const CostModel> cost = default_cost()) {
  Planner p(s, std::move(cost), seed);
  p.run();
  Outcome o{p.best().genes, p.evaluations(), p.generation(), p.status()};
  for (const auto& pop : p.populations())
    for (const auto& ind : pop) o.genes.insert(o.genes.end(), ind.genes.begin(), ind.genes.end());
  return o;
}

/// Genome 0 with 10 individuals and 20 generations.
PlannerSpec base() {
  PlannerSpec s;
  s.individuals = 1;  // 10
  s.end_param = 0;    // 20 generations
  return s;
}

void expect_distinct(const std::vector<Outcome>& v, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j)
      EXPECT_FALSE(v[i] == v[j]) << names[i] << " and " << names[j] << " gave the same run";
}

template <class F>
void check_values(int count, F make, const std::string& field, std::uint64_t seed = 7,
                  std::shared_ptr<const CostModel> cost = default_cost()) {
  std::vector<Outcome> out;
  std::vector<std::string> names;
  for (int v = 0; v < count; ++v) {
    out.push_back(run(make(v), seed, cost));
    names.push_back(field + "=" + std::to_string(v));
  }
  expect_distinct(out, names);
}

TEST(EngineSlotCase1, EveryTestChangesTheRun) {
  PlannerSpec s = base();
  s.end_param = 2;  // 60 generations
  check_values(
      4,
      [&](int v) {
        s.premature = static_cast<PrematureKind>(v);
        return s;
      },
      "Case1", 7, easy_cost());
}

TEST(EngineSlotCase1, StagnationParameters) {
  PlannerSpec s = base();
  s.end_param = 2;  // 60 generations: room for 20 stagnant ones
  std::vector<Outcome> out{run(s)};
  std::vector<std::string> names{"none"};
  s.premature = PrematureKind::Stagnation;
  for (int p = 0; p < 4; ++p) {
    s.premature_param = static_cast<std::uint8_t>(p);
    out.push_back(run(s));
    names.push_back("stagnation param " + std::to_string(p));
    EXPECT_EQ(out.back().status, PlanStatus::Premature) << names.back();
  }
  expect_distinct(out, names);
}

TEST(EngineSlotCase1, HomogenisationParameters) {
  PlannerSpec s = base();
  s.end_param = 2;
  std::vector<Outcome> out{run(s)};
  std::vector<std::string> names{"none"};
  s.individuals = 2;  // 20: shares 0.5 .. 0.9 need 11, 13, 17, 19 near the best
  s.premature = PrematureKind::Homogenisation;
  for (int p = 0; p < 4; ++p) {
    s.premature_param = static_cast<std::uint8_t>(p);
    out.push_back(run(s));
    names.push_back("homogenisation param " + std::to_string(p));
    EXPECT_EQ(out.back().status, PlanStatus::Premature) << names.back();
  }
  expect_distinct(out, names);
}

TEST(EngineSlotCase1, GoalAchievementParameters) {
  // The goal (improve the first success by 1.3 .. 1.1) is reached in jumps, so
  // this uses a steadily improving planner: 10 % elitism, Gaussian mutation, 100 generations.
  PlannerSpec s = base();
  s.elitism = 2;
  s.explore = ExploreKind::Gaussian;
  s.end_param = 4;
  std::vector<Outcome> out{run(s, 1, easy_cost())};
  std::vector<std::string> names{"none"};
  s.premature = PrematureKind::Goal;
  for (int p = 0; p < 4; ++p) {
    s.premature_param = static_cast<std::uint8_t>(p);
    out.push_back(run(s, 1, easy_cost()));
    names.push_back("goal param " + std::to_string(p));
    EXPECT_EQ(out.back().status, PlanStatus::Premature) << names.back();
  }
  expect_distinct(out, names);
  // A stricter goal (larger factor) takes longer.
  for (std::size_t k = 2; k < out.size(); ++k) EXPECT_LE(out[k].generation, out[k - 1].generation);
}

TEST(EngineSlotCase3, RestartChangesTheRun) {
  PlannerSpec s = base();
  s.end_param = 2;
  s.premature = PrematureKind::Stagnation;
  s.premature_param = 0;
  check_values(
      2,
      [&](int v) {
        s.restart = v == 1;
        return s;
      },
      "Case3");
  s.restart = true;
  Planner p(s, default_cost(), 7);
  p.run();
  EXPECT_EQ(p.status(), PlanStatus::Generations);  // a restarted population never ends the run early
  EXPECT_GT(p.population_status()[0].restarts, 0);
}

TEST(EngineSlotCase2, EveryActionAndThresholdChangesTheRun) {
  std::vector<Outcome> out;
  std::vector<std::string> names;
  PlannerSpec s = base();
  s.populations = 1;  // 2
  s.end_param = 2;
  s.division = Division::Island;  // the populations meet every 5 generations and grow alike
  out.push_back(run(s, 1, easy_cost()));
  names.push_back("nothing");
  for (auto a : {SimilarAction::Reset, SimilarAction::Kill, SimilarAction::Adjust})
    for (int p = 0; p < 4; ++p) {
      s.similar = a;
      s.similar_param = static_cast<std::uint8_t>(p);
      out.push_back(run(s, 1, easy_cost()));
      names.push_back("action " + std::to_string(static_cast<int>(a)) + " param " + std::to_string(p));
    }
  expect_distinct(out, names);
}

TEST(EngineSlotDivision, EveryDivisionChangesTheRunWithTwoPopulations) {
  PlannerSpec s = base();
  s.populations = 1;
  check_values(
      4,
      [&](int v) {
        s.division = static_cast<Division>(v);
        return s;
      },
      "Di");
}

TEST(EngineSlotDivision, OnePopulationMakesAllDivisionsTheSame) {
  PlannerSpec s = base();
  const Outcome ref = run(s);
  for (int v = 1; v < 4; ++v) {
    s.division = static_cast<Division>(v);
    EXPECT_EQ(run(s), ref) << "Di=" << v;
  }
}

TEST(EngineSlotMigration, EveryRateChangesTheRun) {
  PlannerSpec s = base();
  s.populations = 1;
  s.individuals = 2;  // 20: 0, 1, 2 and 6 migrants
  check_values(
      4,
      [&](int v) {
        s.migration = static_cast<std::uint8_t>(v);
        return s;
      },
      "Mgrt");
}

TEST(EngineSlotCellular, CellularMatingChangesTheRun) {
  PlannerSpec s = base();
  check_values(
      2,
      [&](int v) {
        s.cellular = v == 1;
        return s;
      },
      "Cell");
}

TEST(EngineSlotCellular, CellularMatingRestrictsDeDonors) {
  PlannerSpec s = base();
  s.exploit = ExploitKind::DeRand1;  // draws its donors from the selected pool
  check_values(
      2,
      [&](int v) {
        s.cellular = v == 1;
        return s;
      },
      "Cell with DE/rand/1");
}

TEST(EngineSlotInjection, EveryShareChangesTheRun) {
  PlannerSpec s = base();
  check_values(
      4,
      [&](int v) {
        s.injection = static_cast<std::uint8_t>(v);
        return s;
      },
      "Injc");
}

TEST(EngineSlotRepair, EveryRepairChangesTheRun) {
  PlannerSpec s = base();
  check_values(
      4,
      [&](int v) {
        s.repair = static_cast<RepairKind>(v);
        return s;
      },
      "Rpar");
}

TEST(EngineSlotAntibody, EveryRateChangesTheRun) {
  PlannerSpec s = base();
  s.individuals = 2;  // 20: 1, 2 and 6 demoted
  s.end_param = 1;    // 40 generations: a dominant genotype forms
  check_values(
      4,
      [&](int v) {
        s.antibody = static_cast<std::uint8_t>(v);
        return s;
      },
      "Anti");
}

TEST(EngineSlotClones, ForbiddingClonesChangesTheRun) {
  PlannerSpec s = base();
  check_values(
      2,
      [&](int v) {
        s.forbid_clones = v == 1;
        return s;
      },
      "Fbcl");
}

TEST(EngineSlotDecay, EveryFactorChangesTheRun) {
  PlannerSpec s = base();
  check_values(
      4,
      [&](int v) {
        s.decay = static_cast<std::uint8_t>(v);
        return s;
      },
      "Decy");
}

TEST(EngineSlotDecay, WorksWithPopulationExplorersAndBothInferRules) {
  for (auto ex : {ExploreKind::Sgwo, ExploreKind::Gaussian})
    for (bool infer : {false, true}) {
      PlannerSpec s = base();
      s.explore = ex;
      s.infer = infer;
      check_values(
          4,
          [&](int v) {
            s.decay = static_cast<std::uint8_t>(v);
            return s;
          },
          "Decy (explore " + std::to_string(static_cast<int>(ex)) + ", infer " + std::to_string(infer) + ")");
    }
}

TEST(EngineSlotPfih, EveryVariantChangesTheRun) {
  PlannerSpec s = base();
  check_values(
      8,
      [&](int v) {
        s.pfih = static_cast<std::uint8_t>(v);
        return s;
      },
      "PFIH");
}

/// Every slot on at once, two populations.
PlannerSpec everything_on() {
  PlannerSpec s = base();
  s.populations = 1;
  s.division = Division::Cegda;
  s.premature = PrematureKind::Stagnation;
  s.premature_param = 0;
  s.restart = true;
  s.similar = SimilarAction::Adjust;
  s.cellular = true;
  s.injection = 2;
  s.repair = RepairKind::Heuristic;
  s.migration = 2;
  s.antibody = 3;
  s.forbid_clones = true;
  s.decay = 2;
  s.pfih = 7;
  s.elitism = 2;
  return s;
}

TEST(EngineSlotContract, SameSeedSameResult) {
  for (const PlannerSpec& s : {base(), everything_on()}) {
    EXPECT_EQ(run(s, 11), run(s, 11));
    EXPECT_FALSE(run(s, 11) == run(s, 12));
  }
}

TEST(EngineSlotContract, PopulationSizesKeptAndGenesFinite) {
  for (auto div : {Division::Default, Division::Island, Division::Maps, Division::Cegda}) {
    PlannerSpec s = everything_on();
    s.division = div;
    Planner p(s, default_cost(), 3);
    p.run({}, [&](const GenerationReport&) {
      ASSERT_EQ(p.populations().size(), 2u);
      for (const auto& pop : p.populations()) {
        ASSERT_EQ(static_cast<int>(pop.size()), population_size(s));
        for (const auto& ind : pop) {
          ASSERT_EQ(static_cast<int>(ind.genes.size()), p.problem().layout().genes());
          for (double g : ind.genes) ASSERT_TRUE(std::isfinite(g));
          ASSERT_TRUE(std::isfinite(ind.eval.fitness));
        }
      }
    });
    EXPECT_EQ(p.status(), PlanStatus::Generations);
    EXPECT_EQ(p.generation(), 20);
  }
}

TEST(EngineSlotContract, StatusStrings) {
  {
    Planner p(base(), default_cost(), 1);
    p.run();
    EXPECT_EQ(p.status(), PlanStatus::Generations);
  }
  {
    PlannerSpec s = base();
    s.end = EndKind::Time;
    s.end_param = 0;  // 2 ms
    Planner p(s, default_cost(), 1);
    p.run();
    EXPECT_EQ(p.status(), PlanStatus::Time);
  }
  {
    Planner p(base(), default_cost(), 1);
    p.run({0, 50, 0});
    EXPECT_EQ(p.status(), PlanStatus::Evaluations);
  }
  {
    PlannerSpec s = base();
    s.end_param = 7;  // 500 generations
    s.premature = PrematureKind::Stagnation;
    s.premature_param = 0;
    Planner p(s, default_cost(), 1);
    p.run();
    EXPECT_EQ(p.status(), PlanStatus::Premature);
    EXPECT_LT(p.generation(), 500);
    EXPECT_TRUE(p.population_status()[0].stopped);
  }
  {
    // Two populations: "premature" once both have stopped.
    PlannerSpec s = base();
    s.populations = 1;
    s.premature = PrematureKind::Stagnation;
    s.end_param = 7;
    Planner p(s, default_cost(), 1);
    p.run();
    EXPECT_EQ(p.status(), PlanStatus::Premature);
    for (const auto& st : p.population_status()) EXPECT_TRUE(st.stopped);
  }
}

TEST(EngineSlotCase2, KillStopsTheFollowerOnly) {
  PlannerSpec s = base();
  s.populations = 1;
  s.end_param = 2;
  s.division = Division::Island;
  s.similar = SimilarAction::Kill;
  Planner p(s, easy_cost(), 1);
  p.run();
  int killed = 0;
  for (const auto& st : p.population_status()) killed += st.killed ? 1 : 0;
  EXPECT_GE(killed, 1);
  for (const auto& st : p.population_status()) {
    if (st.killed) {
      EXPECT_GT(st.stop_generation, 0);
    }
  }
}

// ---- the operators on their own -------------------------------------------

struct Fixture {
  std::shared_ptr<const CostModel> cost = default_cost();
  Problem problem{cost, 8, SmootherKind::Bezier};
  Problem::Workspace ws;
  long evaluations = 0;
  Rng rng{5};
  detail::Evaluator eval{problem, ws, evaluations};
  Population population(int size) {
    Population pop(size);
    for (auto& ind : pop) {
      heuristic_individual(problem, rng, ind.genes);
      eval(ind);
    }
    return pop;
  }
};

TEST(EngineSlotOperators, MigrantAndInjectionCounts) {
  EXPECT_EQ(detail::migrant_count(0.0, 10), 0);
  EXPECT_EQ(detail::migrant_count(1e-5, 10), 1);
  EXPECT_EQ(detail::migrant_count(0.1, 20), 2);
  EXPECT_EQ(detail::migrant_count(0.3, 20), 6);
  EXPECT_EQ(detail::migrant_count(0.3, 1), 0);
  EXPECT_EQ(detail::injection_count(0.0, 10), 0);
  EXPECT_EQ(detail::injection_count(0.1, 10), 1);
  EXPECT_EQ(detail::injection_count(0.3, 10), 3);
  EXPECT_EQ(detail::injection_count(0.3, 5), 2);
}

TEST(EngineSlotOperators, GeneDistanceIsNormalised) {
  Fixture f;
  const Layout& L = f.problem.layout();
  std::vector<double> a(L.lo), b(L.hi);
  EXPECT_DOUBLE_EQ(detail::gene_distance(L, a, a), 0.0);
  EXPECT_DOUBLE_EQ(detail::gene_distance(L, a, b), 1.0);
  EXPECT_DOUBLE_EQ(detail::gene_similarity(L, a, b), 0.0);
}

TEST(EngineSlotOperators, GenesNearIsTheDistanceTestAndStopsEarly) {
  Fixture f;
  const Layout& L = f.problem.layout();
  const int g = L.genes();
  Population pop = f.population(6);
  // Pairs at every distance: far (two heuristic individuals), near (one gene
  // moved a little), equal; thresholds on both sides of each distance.
  std::vector<std::pair<std::vector<double>, std::vector<double>>> pairs;
  for (int i = 1; i < 6; ++i) pairs.emplace_back(pop[0].genes, pop[i].genes);
  for (int k = 0; k < g; k += 3) {
    std::vector<double> b = pop[0].genes;
    b[k] += 0.004 * (L.hi[k] - L.lo[k]) * g;  // a distance of about 0.004 alone
    pairs.emplace_back(pop[0].genes, b);
  }
  pairs.emplace_back(pop[0].genes, pop[0].genes);
  long far_read = 0, far = 0;
  for (const auto& [a, b] : pairs) {
    const double d = detail::gene_distance(L, a, b);
    for (double t : {0.0, d, std::nextafter(d, 1.0), 0.5 * d, 2 * d, detail::kNearDistance}) {
      detail::PairWork w;
      EXPECT_EQ(detail::genes_near(L, a, b, t, w), d < t) << d << " " << t;
      EXPECT_EQ(w.pairs, 1);
      EXPECT_GE(w.genes, 1);
      EXPECT_LE(w.genes, g);
      if (d > 10 * detail::kNearDistance && t == detail::kNearDistance) far_read += w.genes, ++far;
    }
  }
  // Far pairs are decided before half their genes.
  ASSERT_GT(far, 0);
  EXPECT_LT(far_read, far * g / 2);
}

TEST(EngineSlotOperators, CellularMatesAreRingNeighbours) {
  Fixture f;
  Population pop = f.population(10);
  auto sorter = make_sorter(SortKind::Penalty, 0);
  Ranking r;
  sorter->rank(pop, RunState{}, r);
  std::vector<int> parents{0, 5, 3, 3, 9, 1, 7, 2};
  detail::cellular_mates(parents, r);
  for (std::size_t k = 0; k + 1 < parents.size(); k += 2) {
    const int d = std::abs(parents[k] - parents[k + 1]);
    EXPECT_TRUE(std::min(d, 10 - d) >= 1 && std::min(d, 10 - d) <= 2) << parents[k] << " " << parents[k + 1];
  }
}

TEST(EngineSlotOperators, InjectionReplacesTheWorstOnly) {
  Fixture f;
  Population pop = f.population(10);
  auto sorter = make_sorter(SortKind::Penalty, 0);
  Ranking r;
  sorter->rank(pop, RunState{}, r);
  const Population before = pop;
  const long e0 = f.evaluations;
  detail::inject(pop, r, 3, f.problem, f.rng, f.eval);
  EXPECT_EQ(f.evaluations - e0, 3);
  for (int k = 0; k < 10; ++k) {
    const int i = r.order[k];
    if (k < 7)
      EXPECT_EQ(pop[i].genes, before[i].genes);
    else
      EXPECT_NE(pop[i].genes, before[i].genes);
  }
}

TEST(EngineSlotOperators, ForbidClonesLeavesNoDuplicates) {
  Fixture f;
  Population pop = f.population(6);
  for (int i = 1; i < 6; ++i) pop[i] = pop[0];
  EXPECT_EQ(detail::forbid_clones(pop, f.problem, f.rng, f.eval), 5);
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) EXPECT_NE(pop[i].genes, pop[j].genes);
}

TEST(EngineSlotOperators, AntibodyDemotesTheDominantGenotype) {
  Fixture f;
  Population pop = f.population(10);
  for (int i = 1; i < 6; ++i) pop[i] = pop[0];  // a genotype held by 6 of 10
  auto sorter = make_sorter(SortKind::Penalty, 0);
  for (double rate : {1e-5, 0.1, 0.3}) {
    Ranking r;
    sorter->rank(pop, RunState{}, r);
    const Ranking before = r;
    detail::PairWork w;
    detail::Antibody(rate).apply(pop, f.problem.layout(), r, w);
    // Every pair, then the cluster's distances to the dominant one; each reads 1..genes genes.
    EXPECT_EQ(w.pairs, 10 * 9 / 2 + 9);
    EXPECT_GE(w.genes, w.pairs);
    EXPECT_LE(w.genes, w.pairs * f.problem.layout().genes());
    const int demoted = std::max(1, static_cast<int>(std::lround(rate * 10)));
    // The clones but their best-ranked one sink to the end; the others keep their order.
    int sunk = 0;
    for (int k = 10 - demoted; k < 10; ++k) sunk += r.order[k] <= 5 ? 1 : 0;
    EXPECT_EQ(sunk, demoted) << rate;
    for (int i = 0; i < 10; ++i) EXPECT_EQ(r.order[r.rank[i]], i);
    EXPECT_EQ(r.order[0] <= 5, before.order[0] <= 5);
  }
}

TEST(EngineSlotOperators, DecayScalesTheStep) {
  std::vector<double> before{1, 2, 3}, explored{3, 2, 0};
  detail::decay_step(explored, before, 0.5);
  EXPECT_EQ(explored, (std::vector<double>{2, 2, 1.5}));
}

TEST(EngineSlotOperators, RepairAndPfihNeverMakeThingsWorse) {
  Fixture f;
  auto sorter = make_sorter(SortKind::Penalty, 0);
  const RunState st;
  const detail::Better better{*sorter, st};
  Population pop = f.population(10);
  for (auto kind : {RepairKind::Greedy, RepairKind::Random, RepairKind::Heuristic}) {
    detail::Repairer rep(kind);
    int changed = 0;
    for (const auto& ind0 : pop) {
      Individual ind = ind0;
      rep.repair(ind, f.problem, f.rng, f.eval, better);
      EXPECT_FALSE(sorter->better(ind0.eval, ind.eval, st));
      changed += ind.genes != ind0.genes ? 1 : 0;
    }
    EXPECT_GT(changed, 0) << "repair " << static_cast<int>(kind);
  }
  for (int v = 1; v < 8; ++v) {
    Population q = pop;
    Ranking r;
    sorter->rank(q, st, r);
    const long e0 = f.evaluations;
    detail::Pfih pf(v);
    pf.apply(q, r, f.problem, f.eval, better);
    EXPECT_GT(f.evaluations, e0) << v;
    for (int k = 0; k < 10; ++k) EXPECT_FALSE(sorter->better(pop[k].eval, q[k].eval, st)) << v;
  }
  EXPECT_EQ(detail::Pfih(0).targets(10), 0);
  EXPECT_EQ(detail::Pfih(1).targets(10), 1);
  EXPECT_EQ(detail::Pfih(5).targets(10), 2);
  EXPECT_EQ(detail::Pfih(5).targets(40), 4);
}

}  // namespace
}  // namespace evoprog
