// Tests of the constraint-handling sorts non-dominated sorting, α-level
// comparison and number of unfulfilled constraints (src/operators/sort_constraint.cpp)
// and of the population-aware explorations PUS, SGWO, CINF
// (src/operators/explore_swarm.cpp): contracts, one equation check each, and
// that every parameter value changes behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "../../src/operators/operators_internal.hpp"
#include "evoprog/core/error.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/operators/init.hpp"
#include "evoprog/operators/sort.hpp"
#include "evoprog/operators/variation.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/scenario/generator.hpp"
#include "evoprog/search/problem.hpp"

namespace evoprog {
namespace {

constexpr std::array<SortKind, 3> kNewSorts{SortKind::NonDominated, SortKind::AlphaLevel, SortKind::Unfulfilled};

RunState state_at(int t, int T) {
  RunState st;
  st.generation = t;
  st.horizon = T;
  st.progress = std::min(1.0, static_cast<double>(t) / T);
  return st;
}

Individual crafted(double F, std::array<double, 5> g) {
  Individual ind;
  ind.eval.fitness = F;
  ind.eval.g.climb = g[0];
  ind.eval.g.glide = g[1];
  ind.eval.g.min_height = g[2];
  ind.eval.g.no_fly = g[3];
  ind.eval.g.range = g[4];
  ind.eval.success = is_success(ind.eval.g);
  return ind;
}

/// Random crafted population: F uniform, each violation 0 with probability 0.5, else U(0, 0.3).
Population random_population(std::uint64_t seed, int n) {
  Rng rng(seed);
  Population pop;
  for (int i = 0; i < n; ++i) {
    std::array<double, 5> g{};
    for (double& v : g) v = rng.chance(0.5) ? 0.0 : rng.uniform(0.0, 0.3);
    pop.push_back(crafted(rng.uniform(0.0, 10.0), g));
  }
  return pop;
}

Ranking rank_of(const Sorter& s, const Population& pop, const RunState& st) {
  Ranking r;
  s.rank(pop, st, r);
  return r;
}

void expect_ranking_contract(const Ranking& r, std::size_t n) {
  ASSERT_EQ(r.order.size(), n);
  ASSERT_EQ(r.rank.size(), n);
  ASSERT_EQ(r.key.size(), n);
  std::vector<int> sorted = r.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(sorted[i], static_cast<int>(i)) << "order is not a permutation";
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(r.rank[r.order[i]], static_cast<int>(i));
  for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(std::isfinite(r.key[i]));
  for (std::size_t i = 1; i < n; ++i) EXPECT_LE(r.key[r.order[i - 1]], r.key[r.order[i]]) << "keys against the order";
}

struct TestProblem {
  std::shared_ptr<const Scenario> sc = std::make_shared<const Scenario>(default_scenario());
  std::shared_ptr<const Mission> ms = std::make_shared<const Mission>(sc);
  std::shared_ptr<const PaperCost> cost = std::make_shared<const PaperCost>(ms);
  Problem pb{cost, 14, SmootherKind::BSpline};
  Problem::Workspace ws;

  Population population(std::uint64_t seed, int n) {
    Rng rng(seed);
    Population pop(static_cast<std::size_t>(n));
    for (auto& ind : pop) {
      heuristic_individual(pb, rng, ind.genes);
      pb.evaluate(ind.genes, ws, ind.eval);
    }
    return pop;
  }
};

TestProblem& problem() {
  static TestProblem tp;
  return tp;
}

// ---------------------------------------------------------------------------
// Sorts

TEST(SortOpContract, EveryVariantRanksConsistentlyAndDeterministically) {
  std::vector<Population> pops{random_population(1, 40), random_population(2, 7), problem().population(3, 30)};
  pops.push_back(Population(1, crafted(1.0, {})));
  for (SortKind kind : kNewSorts)
    for (int p = 0; p < 8; ++p) {
      const auto s = make_sorter(kind, p);
      for (const auto& pop : pops)
        for (const RunState& st : {state_at(0, 100), state_at(20, 100), state_at(70, 100)}) {
          SCOPED_TRACE(testing::Message() << "kind " << static_cast<int>(kind) << " param " << p);
          const Ranking r = rank_of(*s, pop, st);
          expect_ranking_contract(r, pop.size());
          const Ranking again = rank_of(*make_sorter(kind, p), pop, st);
          EXPECT_EQ(r.order, again.order);
          EXPECT_EQ(r.key, again.key);
          for (std::size_t i = 0; i < pop.size(); ++i) {
            EXPECT_FALSE(s->better(pop[i].eval, pop[i].eval, st)) << "better is not irreflexive";
            for (std::size_t j = 0; j < pop.size(); ++j) {
              if (!s->better(pop[i].eval, pop[j].eval, st)) continue;
              EXPECT_FALSE(s->better(pop[j].eval, pop[i].eval, st)) << "better is not asymmetric";
              // α-level and unfulfilled: better is the sort's order; NSGA-II: a
              // dominating individual sits in an earlier front, and feasible-first
              // variants put a feasible individual ahead of an infeasible one.
              const bool plain_nd = kind == SortKind::NonDominated && (p & 2) == 0 && pop[i].eval.g.violated() == 0 &&
                                    pop[j].eval.g.violated() > 0;
              if (!plain_nd) {
                EXPECT_LT(r.rank[i], r.rank[j]);
              }
            }
          }
        }
    }
}

TEST(SortOpContract, MakeSorterBuildsEveryVariant) {
  for (SortKind kind : kNewSorts) {
    for (int p = 0; p < 8; ++p) EXPECT_NO_THROW(make_sorter(kind, p));
    EXPECT_THROW(make_sorter(kind, 8), ConfigError);
  }
}

TEST(SortOpNonDominated, KnownFrontsAndCrowding) {
  // (F, V) with V the climb violation: front 0 = {(1,3), (2,2), (3,1)},
  // front 1 = {(2,3), (3,2), (4,1.5)}, front 2 = {(5,5)}.
  Population pop{crafted(5, {5, 0, 0, 0, 0}), crafted(2, {2, 0, 0, 0, 0}),   crafted(3, {2, 0, 0, 0, 0}),
                 crafted(1, {3, 0, 0, 0, 0}), crafted(4, {1.5, 0, 0, 0, 0}), crafted(3, {1, 0, 0, 0, 0}),
                 crafted(2, {3, 0, 0, 0, 0})};
  const std::array<int, 7> front{2, 0, 1, 0, 1, 0, 1};
  const auto s = make_sorter(SortKind::NonDominated, 0);
  const Ranking r = rank_of(*s, pop, state_at(0, 100));
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(std::floor(r.key[i]), front[i]) << i;
    EXPECT_LT(r.key[i], front[i] + 1.0);
  }
  // Front 0: the two boundary points (infinite crowding, index order) then (2,2).
  EXPECT_EQ(r.order[0], 3);
  EXPECT_EQ(r.order[1], 5);
  EXPECT_EQ(r.order[2], 1);
  // Front 1 boundaries (2,3) and (4,1.5) before (3,2); then (5,5).
  EXPECT_EQ(r.order[3], 4);
  EXPECT_EQ(r.order[4], 6);
  EXPECT_EQ(r.order[5], 2);
  EXPECT_EQ(r.order[6], 0);
  // Within-front order by F (bit 2): front 0 is (1,3), (2,2), (3,1).
  const Ranking rf = rank_of(*make_sorter(SortKind::NonDominated, 4), pop, state_at(0, 100));
  EXPECT_EQ((std::vector<int>{rf.order[0], rf.order[1], rf.order[2]}), (std::vector<int>{3, 1, 5}));
  // better = Pareto dominance in (F, V), feasibility first.
  const RunState st = state_at(0, 100);
  EXPECT_TRUE(s->better(pop[3].eval, pop[6].eval, st));   // (1,3) dominates (2,3)
  EXPECT_FALSE(s->better(pop[3].eval, pop[5].eval, st));  // (1,3) vs (3,1): neither
  EXPECT_FALSE(s->better(pop[5].eval, pop[3].eval, st));
  EXPECT_TRUE(s->better(crafted(100, {}).eval, pop[3].eval, st));  // feasible first
  EXPECT_FALSE(s->better(pop[3].eval, crafted(100, {}).eval, st));
}

/// Deb's fast non-dominated sort, pair by pair (Deb et al. 2002): the fronts
/// that the sweep of sort_constraint.cpp must reproduce.
std::vector<int> reference_fronts(const std::vector<std::array<double, 2>>& obj, const std::vector<int>& ids,
                                  int offset, std::vector<int>& front) {
  const auto dom = [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
  };
  std::vector<int> left(ids);
  int f = offset;
  while (!left.empty()) {
    std::vector<int> now, rest;
    for (int p : left) {
      const bool dominated = std::any_of(left.begin(), left.end(), [&](int q) { return dom(obj[q], obj[p]); });
      (dominated ? rest : now).push_back(p);
    }
    for (int p : now) front[p] = f;
    ++f;
    left.swap(rest);
  }
  return front;
}

TEST(SortOpNonDominated, FrontsAreDebsOnPopulationsWithTiesAndInfinities) {
  // Objectives from small sets (many ties and duplicates), some F NaN or
  // infinite: every variant's front (the key's integer part) is the one
  // Deb's pairwise sort gives.
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Rng rng(seed);
    const int n = 1 + static_cast<int>(rng.index(seed % 3 == 0 ? 300 : 40));
    Population pop;
    for (int i = 0; i < n; ++i) {
      std::array<double, 5> g{};
      for (double& v : g) v = rng.chance(0.6) ? 0.0 : 0.1 * static_cast<double>(1 + rng.index(3));
      double F = static_cast<double>(rng.index(6));
      if (rng.chance(0.03)) F = std::nan("");
      if (rng.chance(0.03)) F = std::numeric_limits<double>::infinity();
      pop.push_back(crafted(F, g));
    }
    for (int p = 0; p < 4; ++p) {
      const Ranking r = rank_of(*make_sorter(SortKind::NonDominated, p), pop, state_at(0, 10));
      std::vector<std::array<double, 2>> obj(n);
      std::vector<int> feas, infeas, all;
      for (int i = 0; i < n; ++i) {
        const Evaluation& e = pop[i].eval;
        const double F = std::isnan(e.fitness) ? std::numeric_limits<double>::infinity() : e.fitness;
        obj[i] = {F, (p & 1) ? static_cast<double>(e.g.violated()) : e.g.total()};
        (e.g.violated() == 0 ? feas : infeas).push_back(i);
        all.push_back(i);
      }
      std::vector<int> front(n, -1);
      if (p & 2) {
        reference_fronts(obj, feas, 0, front);
        int fronts = 0;
        for (int i : feas) fronts = std::max(fronts, front[i] + 1);
        reference_fronts(obj, infeas, fronts, front);
      } else {
        reference_fronts(obj, all, 0, front);
      }
      for (int i = 0; i < n; ++i) ASSERT_EQ(std::floor(r.key[i]), front[i]) << "seed " << seed << " param " << p;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 240);
}

TEST(SortOpNonDominated, FeasibleFirstAndViolationCount) {
  // An infeasible individual with a low F and a feasible one with a high F are
  // mutually non-dominated in (F, V); with feasible-first the feasible one leads.
  Population pop{crafted(1, {0.5, 0, 0, 0, 0}), crafted(10, {})};
  const Ranking plain = rank_of(*make_sorter(SortKind::NonDominated, 0), pop, state_at(0, 10));
  EXPECT_EQ(std::floor(plain.key[0]), 0.0);
  EXPECT_EQ(std::floor(plain.key[1]), 0.0);
  const Ranking ff = rank_of(*make_sorter(SortKind::NonDominated, 2), pop, state_at(0, 10));
  EXPECT_EQ(ff.order[0], 1);
  EXPECT_GE(ff.key[0], 1.0);
  // V as a count (bit 0): (F=1, two small violations) vs (F=2, one large): the
  // first dominates on total violation 0.2 < 1, not on count 2 > 1.
  Population q{crafted(2, {1, 0, 0, 0, 0}), crafted(1, {0.1, 0.1, 0, 0, 0})};
  EXPECT_EQ(std::floor(rank_of(*make_sorter(SortKind::NonDominated, 0), q, state_at(0, 10)).key[0]), 1.0);
  EXPECT_EQ(std::floor(rank_of(*make_sorter(SortKind::NonDominated, 1), q, state_at(0, 10)).key[0]), 0.0);
}

TEST(SortOpAlphaLevel, ScheduleMatchesGenomeTable) {
  const int T = 100;
  for (int t = 0; t < 50; ++t) {
    const RunState st = state_at(t, T);
    const double p = st.progress;
    EXPECT_DOUBLE_EQ(detail::alpha_level(0, st), p);
    EXPECT_DOUBLE_EQ(detail::alpha_level(1, st), 1.0 / (1.0 + std::exp(-(t - T / 2.0))));
    EXPECT_DOUBLE_EQ(detail::alpha_level(2, st), p * p);
    EXPECT_DOUBLE_EQ(detail::alpha_level(3, st), p * p * p);
    EXPECT_DOUBLE_EQ(detail::alpha_level(6, st), 1.0 / (1.0 + std::exp(-(10 * p - 4))));
    EXPECT_DOUBLE_EQ(detail::alpha_level(7, st), 1.0 / (1.0 + std::exp(-(20 * p - 4))));
  }
  // The recursions α <- 0.99α + 0.01 and α <- 0.95α + 0.05 from α_0 = 0.
  double a99 = 0, a95 = 0;
  for (int t = 0; t < 50; ++t) {
    EXPECT_NEAR(detail::alpha_level(4, state_at(t, T)), a99, 1e-12) << t;
    EXPECT_NEAR(detail::alpha_level(5, state_at(t, T)), a95, 1e-12) << t;
    a99 = 0.99 * a99 + 0.01;
    a95 = 0.95 * a95 + 0.05;
  }
  for (int p = 0; p < 8; ++p)
    for (int t : {50, 51, 80, 100}) EXPECT_EQ(detail::alpha_level(p, state_at(t, T)), 1.0);
}

TEST(SortOpAlphaLevel, OrdersByMuBelowAlphaAndByFAbove) {
  // Climb violations 0.5, 1, 1.5: median 1, scale b = 2, μ = 0.75, 0.5, 0.25.
  Population pop{crafted(30, {}), crafted(20, {0.5, 0, 0, 0, 0}), crafted(10, {1.0, 0, 0, 0, 0}),
                 crafted(0, {1.5, 0, 0, 0, 0})};
  // α = t/T = 0.4: μ >= α for the first three (ordered by F), μ = 0.25 last.
  const auto lin = make_sorter(SortKind::AlphaLevel, 0);
  EXPECT_EQ(rank_of(*lin, pop, state_at(40, 100)).order, (std::vector<int>{2, 1, 0, 3}));
  // α = sigmoid(10·0.45 - 4) = 0.62: F orders {1, μ = 0.75}, then μ descending.
  const auto sig = make_sorter(SortKind::AlphaLevel, 6);
  EXPECT_EQ(rank_of(*sig, pop, state_at(45, 100)).order, (std::vector<int>{1, 0, 2, 3}));
  // t >= T/2: α = 1, only the feasible one is compared by F: order by μ.
  EXPECT_EQ(rank_of(*sig, pop, state_at(50, 100)).order, (std::vector<int>{0, 1, 2, 3}));
  // t = 0, α = t/T = 0: everything is α-satisfied, order by F.
  EXPECT_EQ(rank_of(*lin, pop, state_at(0, 100)).order, (std::vector<int>{3, 2, 1, 0}));
  // better() follows the same rule.
  const RunState st = state_at(40, 100);
  rank_of(*lin, pop, st);
  EXPECT_TRUE(lin->better(pop[2].eval, pop[0].eval, st));  // both above α: F
  EXPECT_TRUE(lin->better(pop[1].eval, pop[3].eval, st));  // μ 0.75 vs 0.25 below α: μ
  EXPECT_FALSE(lin->better(pop[3].eval, pop[1].eval, st));
  // Equal μ = 0.5 below α = 0.62: F decides (scale b = 3, μ = 0.5, 0.5, 0.83).
  Population eq{crafted(5, {1.5, 0, 0, 0, 0}), crafted(4, {1.5, 0, 0, 0, 0}), crafted(0, {0.5, 0, 0, 0, 0})};
  EXPECT_EQ(rank_of(*sig, eq, state_at(45, 100)).order, (std::vector<int>{2, 1, 0}));
}

TEST(SortOpUnfulfilled, OrdersByCountThenTieBreak) {
  Population pop{crafted(0, {1, 1, 1, 0, 0}), crafted(1, {1, 1, 0, 0, 0}), crafted(2, {0, 0, 0, 0, 3}), crafted(3, {}),
                 crafted(4, {0.5, 0, 0, 0, 0})};
  // Counts 3, 2, 1, 0, 1; ties among count 1 by F (param 0) or by violation (param 1).
  EXPECT_EQ(rank_of(*make_sorter(SortKind::Unfulfilled, 0), pop, state_at(0, 10)).order,
            (std::vector<int>{3, 2, 4, 1, 0}));
  EXPECT_EQ(rank_of(*make_sorter(SortKind::Unfulfilled, 1), pop, state_at(0, 10)).order,
            (std::vector<int>{3, 4, 2, 1, 0}));
  const Ranking r = rank_of(*make_sorter(SortKind::Unfulfilled, 0), pop, state_at(0, 10));
  EXPECT_EQ(std::floor(r.key[0]), 3.0);
  EXPECT_EQ(std::floor(r.key[3]), 0.0);
  // Tolerance 0.1 (bit 1): a violation of 0.05 does not count.
  Population tol{crafted(5, {0.05, 0, 0, 0, 0}), crafted(1, {0.2, 0, 0, 0, 0})};
  EXPECT_EQ(rank_of(*make_sorter(SortKind::Unfulfilled, 0), tol, state_at(0, 10)).order[0], 1);
  EXPECT_EQ(rank_of(*make_sorter(SortKind::Unfulfilled, 2), tol, state_at(0, 10)).order[0], 0);
  // Cap at 1 (bit 2): three violations tie with one; F decides.
  Population cap{crafted(9, {1, 0, 0, 0, 0}), crafted(1, {1, 1, 1, 0, 0})};
  EXPECT_EQ(rank_of(*make_sorter(SortKind::Unfulfilled, 0), cap, state_at(0, 10)).order[0], 0);
  EXPECT_EQ(rank_of(*make_sorter(SortKind::Unfulfilled, 4), cap, state_at(0, 10)).order[0], 1);
  const auto s = make_sorter(SortKind::Unfulfilled, 0);
  EXPECT_TRUE(s->better(pop[3].eval, pop[2].eval, state_at(0, 10)));
  EXPECT_TRUE(s->better(pop[2].eval, pop[4].eval, state_at(0, 10)));  // same count, lower F
}

TEST(SortOpParams, EverySortParamChangesTheOrder) {
  std::vector<Population> pops;
  for (std::uint64_t seed = 10; seed < 16; ++seed) pops.push_back(random_population(seed, 40));
  // α-level: μ on a fine grid (climb violation c·(1 - k/400)), F = k, so the
  // first individual reveals the threshold α(t) at t = 20 of 100.
  Population grid;
  for (int k = 0; k <= 400; ++k) grid.push_back(crafted(k, {1.0 - k / 400.0, 0, 0, 0, 0}));
  pops.push_back(grid);
  const RunState st = state_at(20, 100);
  for (SortKind kind : kNewSorts) {
    std::vector<std::vector<std::vector<int>>> orders(8);
    for (int p = 0; p < 8; ++p)
      for (const auto& pop : pops) orders[p].push_back(rank_of(*make_sorter(kind, p), pop, st).order);
    for (int p = 0; p < 8; ++p)
      for (int q = p + 1; q < 8; ++q)
        EXPECT_NE(orders[p], orders[q]) << "kind " << static_cast<int>(kind) << ": params " << p << " and " << q
                                        << " give the same order on every test population";
  }
}

// ---------------------------------------------------------------------------
// Explorations

constexpr std::array<ExploreKind, 3> kSwarm{ExploreKind::Pus, ExploreKind::Sgwo, ExploreKind::Cinf};

struct Generation {
  Population pop;
  Ranking ranking;
  std::vector<Child> children;  // child k = copy of pop[k], parent k (a DE-like generation)
};

Generation generation(std::uint64_t seed, int n) {
  Generation g;
  g.pop = problem().population(seed, n);
  for (int i = 0; i < n; ++i) g.pop[i].unsuccessful = i % 12;  // some stagnant for every CINF threshold
  make_sorter(SortKind::Penalty, 0)->rank(g.pop, state_at(0, 100), g.ranking);
  for (int i = 0; i < n; ++i) g.children.push_back({g.pop[i].genes, i});
  return g;
}

std::vector<Child> run_explorer(const Explorer& e, Generation& g, double progress, std::uint64_t seed,
                                std::vector<char>& changed) {
  Rng rng(seed);
  RunState st;
  st.progress = progress;
  st.horizon = 100;
  st.generation = static_cast<int>(progress * 100);
  OperatorContext ctx{problem().pb, rng, st, problem().ws};
  std::vector<Child> out = g.children;
  e.explore_population(out, g.pop, g.ranking, ctx, changed);
  return out;
}

TEST(ExploreOpContract, SizeFinitenessDeterminism) {
  Generation g = generation(5, 24);
  for (ExploreKind kind : kSwarm)
    for (int p = 0; p < 4; ++p)
      for (double progress : {0.0, 0.5, 0.95}) {
        SCOPED_TRACE(testing::Message() << "kind " << static_cast<int>(kind) << " param " << p);
        const auto e = make_explorer(kind, p);
        std::vector<char> changed, changed2;
        const auto a = run_explorer(*e, g, progress, 42, changed);
        const auto b = run_explorer(*make_explorer(kind, p), g, progress, 42, changed2);
        ASSERT_EQ(a.size(), g.children.size());
        ASSERT_EQ(changed.size(), a.size());
        EXPECT_EQ(changed, changed2);
        bool any = false;
        for (std::size_t k = 0; k < a.size(); ++k) {
          EXPECT_EQ(a[k].parent, g.children[k].parent);
          ASSERT_EQ(a[k].genes.size(), g.children[k].genes.size());
          EXPECT_EQ(a[k].genes, b[k].genes) << "same seed, different output";
          for (double v : a[k].genes) EXPECT_TRUE(std::isfinite(v));
          EXPECT_EQ(changed[k] != 0, a[k].genes != g.children[k].genes) << k;
          any = any || changed[k];
        }
        EXPECT_TRUE(any) << "nothing explored";
        // Alone, without the population, they refuse rather than do nothing.
        Rng rng(1);
        RunState st;
        OperatorContext ctx{problem().pb, rng, st, problem().ws};
        std::vector<double> genes = g.children[0].genes;
        EXPECT_THROW(e->explore(genes, ctx), std::logic_error);
      }
}

TEST(ExploreOpContract, DefaultExplorePopulationIsExplorePerChild) {
  Generation g = generation(6, 10);
  const auto e = make_explorer(ExploreKind::Gaussian, 1);
  std::vector<char> changed;
  const auto batch = run_explorer(*e, g, 0.3, 9, changed);
  Rng rng(9);
  RunState st;
  st.progress = 0.3;
  st.horizon = 100;
  st.generation = 30;
  OperatorContext ctx{problem().pb, rng, st, problem().ws};
  for (std::size_t k = 0; k < g.children.size(); ++k) {
    std::vector<double> genes = g.children[k].genes;
    EXPECT_EQ(e->explore(genes, ctx), changed[k] != 0);
    EXPECT_EQ(genes, batch[k].genes);
  }
}

TEST(ExploreOpPus, WorseHalfReplacedNearBetterHalf) {
  Generation g = generation(7, 21);
  const Layout& L = problem().pb.layout();
  const std::array<double, 4> a{0.01, 0.02, 0.05, 0.1};
  for (int p = 0; p < 4; ++p) {
    std::vector<char> changed;
    const auto out = run_explorer(*make_explorer(ExploreKind::Pus, p), g, 0.2, 3, changed);
    const int n = 21, half = n / 2;
    // Children's parents are 0..n-1, so the child of rank r is child order[r].
    for (int r = 0; r < n - half; ++r) {
      const int k = g.ranking.order[r];
      EXPECT_EQ(out[k].genes, g.children[k].genes) << "better half and middle are kept";
      EXPECT_FALSE(changed[k]);
    }
    for (int r = 0; r < half; ++r) {
      const int better = g.ranking.order[r], worse = g.ranking.order[n - half + r];
      EXPECT_TRUE(changed[worse]);
      for (std::size_t j = 0; j < L.lo.size(); ++j) {
        const double d = out[worse].genes[j] - g.children[better].genes[j];
        EXPECT_GE(d, 0.0);
        EXPECT_LT(d, a[p] * (L.hi[j] - L.lo[j]) + 1e-9);
      }
    }
  }
}

double mean_distance(const std::vector<Child>& c, const std::vector<double>& G) {
  double s = 0;
  for (const auto& ch : c)
    for (std::size_t j = 0; j < G.size(); ++j) s += std::abs(ch.genes[j] - G[j]);
  return s / static_cast<double>(c.size() * G.size());
}

double mean_step(const std::vector<Child>& a, const std::vector<Child>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t j = 0; j < a[k].genes.size(); ++j) s += std::abs(a[k].genes[j] - b[k].genes[j]);
  return s / static_cast<double>(a.size() * a[0].genes.size());
}

TEST(ExploreOpSgwo, StepsShrinkWithAAndLeaderFormApproachesGbest) {
  Generation g = generation(8, 30);
  const std::vector<double>& G = g.pop[g.ranking.order[0]].genes;
  std::vector<char> changed;
  // a = 2 - 2t/T: at t = T nothing moves under eq. `genotype_of_SGWO` and the
  // leader-centred form lands exactly on G_best.
  EXPECT_EQ(mean_step(run_explorer(*make_explorer(ExploreKind::Sgwo, 0), g, 1.0, 1, changed), g.children), 0.0);
  for (const auto& c : run_explorer(*make_explorer(ExploreKind::Sgwo, 2), g, 1.0, 1, changed))
    for (std::size_t j = 0; j < G.size(); ++j) EXPECT_NEAR(c.genes[j], G[j], 1e-9);
  // Late steps (a = 0.1) are small against early ones (a = 2): |ΔP| = |A|·D, E|A| = a/2.
  const double early = mean_step(run_explorer(*make_explorer(ExploreKind::Sgwo, 0), g, 0.0, 2, changed), g.children);
  const double late = mean_step(run_explorer(*make_explorer(ExploreKind::Sgwo, 0), g, 0.95, 2, changed), g.children);
  EXPECT_GT(early, 0.0);
  EXPECT_LT(late, 0.15 * early);
  // Leader-centred late in the run: E[P'] = G_best, the population closes in on it.
  const double before = mean_distance(g.children, G);
  const double after = mean_distance(run_explorer(*make_explorer(ExploreKind::Sgwo, 2), g, 0.9, 3, changed), G);
  EXPECT_LT(after, 0.5 * before);
  // Eq. `genotype_of_SGWO` is centred on P: E[P' - P] = 0 per gene, checked on the mean over many draws.
  Generation one = g;
  one.children.assign(4000, g.children[g.ranking.order.back()]);
  const auto moved = run_explorer(*make_explorer(ExploreKind::Sgwo, 0), one, 0.5, 4, changed);
  for (std::size_t j = 0; j < G.size(); ++j) {
    double mean = 0, size = 0;
    for (const auto& c : moved) {
      mean += c.genes[j] - one.children[0].genes[j];
      size += std::abs(c.genes[j] - one.children[0].genes[j]);
    }
    EXPECT_LT(std::abs(mean), 0.1 * size) << "gene " << j;
  }
  // Share 0.5 (params 1, 3): about half the children move.
  run_explorer(*make_explorer(ExploreKind::Sgwo, 1), one, 0.5, 5, changed);
  const long moved_count = std::count(changed.begin(), changed.end(), 1);
  EXPECT_GT(moved_count, 1800);
  EXPECT_LT(moved_count, 2200);
}

TEST(ExploreOpCinf, ChangesOnlyStagnantChildrenByTheCollectiveVector) {
  Generation g = generation(9, 24);
  const std::array<int, 4> T{2, 3, 5, 8};
  for (int p = 0; p < 4; ++p) {
    std::vector<char> changed;
    const auto out = run_explorer(*make_explorer(ExploreKind::Cinf, p), g, 0.3, 11 + p, changed);
    int stagnant_changed = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Individual& self = g.pop[g.children[k].parent];
      if (self.unsuccessful <= T[p]) {
        EXPECT_EQ(out[k].genes, g.children[k].genes) << "CUU " << self.unsuccessful << " <= T " << T[p];
        EXPECT_FALSE(changed[k]);
        continue;
      }
      // Every gene is P_i,j or the j-th gene of Σ w_k P_k for one m in [1, rank_i + 1].
      const int rank_i = g.ranking.rank[g.children[k].parent];
      bool some_m = false;
      for (int m = 1; m <= rank_i + 1 && !some_m; ++m) {
        bool ok = true;
        for (std::size_t j = 0; j < self.genes.size() && ok; ++j) {
          double c = 0;
          for (int q = 1; q <= m; ++q)
            c += (m - q + 1) / (0.5 * m * (m + 1.0)) * g.pop[g.ranking.order[q - 1]].genes[j];
          ok = out[k].genes[j] == self.genes[j] || std::abs(out[k].genes[j] - c) < 1e-9;
        }
        some_m = ok;
      }
      EXPECT_TRUE(some_m) << "child " << k << " is not a mix of P_i and a collective vector";
      stagnant_changed += changed[k] ? 1 : 0;
    }
    EXPECT_GT(stagnant_changed, 0);
  }
}

TEST(ExploreOpContract, MakeExplorerBuildsEverySwarmVariant) {
  for (ExploreKind kind : kSwarm) {
    for (int p = 0; p < 4; ++p) EXPECT_NO_THROW(make_explorer(kind, p));
    EXPECT_THROW(make_explorer(kind, 4), ConfigError);
  }
}

}  // namespace
}  // namespace evoprog
