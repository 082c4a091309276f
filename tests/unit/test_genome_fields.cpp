// Every value of every genome field changes what the planner does on a fixed
// scenario and seed, so that no value is silently ignored (docs/genome.md).
// This file covers the initialisation, sort, selection, exploitation,
// exploration and ending fields (#CP, #P, #I, Cv, So, So_param, Elitism, Rank,
// Se, Se_param, Exploit, Exploit_param, Twins, Explore, Explore_param, Infer,
// End, End_param); tests/unit/test_engine_slots.cpp covers the "other
// operators" (Case1/2/3, Di, Mgrt, Cell, Injc, Rpar, Anti, Fbcl, Decy, PFIH).
// Method: a base spec, one field varied over all its values, and every pair of
// runs must differ in their signature (best genes, final populations' genes,
// evaluations, generation). Also: decode and encode are inverse bijections.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {
namespace {

std::shared_ptr<const CostModel> cost_on(const Scenario& scenario) {
  auto sc = std::make_shared<const Scenario>(scenario);
  auto ms = std::make_shared<const Mission>(sc);
  return std::make_shared<const PaperCost>(ms);
}

/// The paper's cost on the built-in default scenario.
std::shared_ptr<const CostModel> default_cost() {
  static const auto cost = cost_on(default_scenario());
  return cost;
}

/// The paper's cost on the default scenario for a short mission, 20 map units
/// from (123, 58) to (122, 38): its paths are nearly feasible, so a population
/// holds feasible individuals, individuals within the success tolerance 0.1 on
/// every constraint, and individuals that trade a small violation for a lower
/// F. The sorts' parameters (feasibility first, tolerance 0.1, penalty
/// coefficient) only act on such populations; on the full default mission no
/// path is feasible for many generations.
std::shared_ptr<const CostModel> short_mission_cost() {
  static const auto cost = [] {
    auto sc = std::make_shared<const Scenario>(default_scenario());
    auto ms = std::make_shared<const Mission>(sc, Vec2{123, 58}, Vec2{122, 38});
    return std::make_shared<const PaperCost>(ms);
  }();
  return cost;
}

/// What a run leaves behind, compared between field values.
struct Signature {
  std::vector<double> genes;  ///< the best path's, then every final individual's
  long evaluations = 0;
  int generation = 0;
  friend bool operator==(const Signature&, const Signature&) = default;
};

Signature run(const PlannerSpec& s, const std::shared_ptr<const CostModel>& cost = default_cost(),
              std::uint64_t seed = 7) {
  Planner p(s, cost, seed);
  p.run();
  Signature sig{p.best().genes, p.evaluations(), p.generation()};
  for (const auto& pop : p.populations())
    for (const auto& ind : pop) sig.genes.insert(sig.genes.end(), ind.genes.begin(), ind.genes.end());
  return sig;
}

/// The registry's on-board GA, cut to 20 individuals and 20 generations.
PlannerSpec base() {
  PlannerSpec s = find_planner("ga").spec;
  s.individuals = 2;  // 20
  s.end = EndKind::Generations;
  s.end_param = 0;  // 20 generations
  return s;
}

/// Runs `make(v)` for v = 0 .. count-1 and expects every pair of runs to differ.
template <class F>
void expect_all_distinct(const std::string& field, int count, F make,
                         const std::shared_ptr<const CostModel>& cost = default_cost(), std::uint64_t seed = 7) {
  std::vector<Signature> out;
  for (int v = 0; v < count; ++v) out.push_back(run(make(v), cost, seed));
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j)
      EXPECT_FALSE(out[i] == out[j]) << field << "=" << i << " and " << field << "=" << j << " gave the same run";
}

std::uint8_t u8(int v) { return static_cast<std::uint8_t>(v); }

// ---- initialisation and smoothing -----------------------------------------

TEST(GenomeFieldsInit, ControlPointRule) {
  PlannerSpec s = base();
  expect_all_distinct("#CP", 4, [&](int v) {
    s.control_points = static_cast<ControlPointRule>(v);
    return s;
  });
}

TEST(GenomeFieldsInit, Populations) {
  PlannerSpec s = base();
  expect_all_distinct("#P", 4, [&](int v) {
    s.populations = u8(v);
    return s;
  });
  for (int v = 0; v < 4; ++v) {
    s.populations = u8(v);
    Planner p(s, default_cost(), 7);
    EXPECT_EQ(static_cast<int>(p.populations().size()), population_count(s)) << "#P=" << v;
  }
}

TEST(GenomeFieldsInit, Individuals) {
  PlannerSpec s = base();
  expect_all_distinct("#I", 8, [&](int v) {
    s.individuals = u8(v);
    return s;
  });
  for (int v = 0; v < 8; ++v) {
    s.individuals = u8(v);
    Planner p(s, default_cost(), 7);
    EXPECT_EQ(static_cast<int>(p.populations().at(0).size()), population_size(s)) << "#I=" << v;
  }
}

TEST(GenomeFieldsInit, Smoother) {
  PlannerSpec s = base();
  expect_all_distinct("Cv", 4, [&](int v) {
    s.smoother = static_cast<SmootherKind>(v);
    return s;
  });
}

// ---- sorting and ranking ---------------------------------------------------

TEST(GenomeFieldsSort, Sort) {
  PlannerSpec s = base();
  expect_all_distinct("So", 4, [&](int v) {
    s.sort = static_cast<SortKind>(v);
    return s;
  });
}

TEST(GenomeFieldsSort, SortParamUnderEverySort) {
  // Roulette on the sort's key: the key is class + place within the class, so
  // a parameter that moves an individual to another class (feasible first,
  // tolerance 0.1) changes its weight even where the order stays the same.
  // 100 individuals and 100 generations on the short mission (with 40, the
  // feasibility-first and tolerance bits coincide for some seeds).
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("So=" + std::to_string(k));
    PlannerSpec s = base();
    s.individuals = 4;  // 100
    s.end_param = 4;    // 100 generations
    s.selection = SelectionKind::Roulette;
    s.selection_param = 0;  // on the key, no duplicates
    s.sort = static_cast<SortKind>(k);
    expect_all_distinct(
        "So_param", 8,
        [&](int v) {
          s.sort_param = u8(v);
          return s;
        },
        short_mission_cost());
  }
}

TEST(GenomeFieldsSort, Elitism) {
  // 20 individuals: 0, 1, 2 and 4 elites.
  PlannerSpec s = base();
  expect_all_distinct("Elitism", 4, [&](int v) {
    s.elitism = u8(v);
    return s;
  });
}

TEST(GenomeFieldsSort, RankUnderRankScoreSelections) {
  struct Sel {
    SelectionKind kind;
    int param;
  };
  for (Sel sel : {Sel{SelectionKind::Sus, 0}, Sel{SelectionKind::Sus, 3}, Sel{SelectionKind::Roulette, 2},
                  Sel{SelectionKind::Roulette, 3}}) {
    SCOPED_TRACE("Se=" + std::to_string(static_cast<int>(sel.kind)) + " Se_param=" + std::to_string(sel.param));
    PlannerSpec s = base();
    s.selection = sel.kind;
    s.selection_param = u8(sel.param);
    expect_all_distinct("Rank", 4, [&](int v) {
      s.rank = static_cast<RankKind>(v);
      return s;
    });
  }
}

// ---- selection -------------------------------------------------------------

TEST(GenomeFieldsSelection, Selection) {
  PlannerSpec s = base();
  expect_all_distinct("Se", 4, [&](int v) {
    s.selection = static_cast<SelectionKind>(v);
    return s;
  });
}

TEST(GenomeFieldsSelection, SelectionParamUnderEverySelection) {
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("Se=" + std::to_string(k));
    PlannerSpec s = base();
    s.selection = static_cast<SelectionKind>(k);
    expect_all_distinct("Se_param", 4, [&](int v) {
      s.selection_param = u8(v);
      return s;
    });
  }
}

// ---- exploitation ----------------------------------------------------------

TEST(GenomeFieldsExploit, Exploit) {
  PlannerSpec s = base();
  expect_all_distinct("Exploit", 8, [&](int v) {
    s.exploit = static_cast<ExploitKind>(v);
    return s;
  });
}

TEST(GenomeFieldsExploit, ExploitParamUnderEveryOperator) {
  for (int k = 0; k < 8; ++k) {
    SCOPED_TRACE("Exploit=" + std::to_string(k));
    PlannerSpec s = base();
    s.exploit = static_cast<ExploitKind>(k);
    expect_all_distinct("Exploit_param", 4, [&](int v) {
      s.exploit_param = u8(v);
      return s;
    });
  }
}

TEST(GenomeFieldsExploit, TwinsUnderTwoChildOperators) {
  for (auto k : {ExploitKind::NPoint, ExploitKind::Uniform, ExploitKind::Arithmetic, ExploitKind::Commensalism}) {
    SCOPED_TRACE("Exploit=" + std::to_string(static_cast<int>(k)));
    PlannerSpec s = base();
    s.exploit = k;
    expect_all_distinct("Twins", 2, [&](int v) {
      s.twins = v == 1;
      return s;
    });
  }
}

// ---- exploration -----------------------------------------------------------

/// A base in which `e` acts: CINF only rebuilds children of stagnant parents,
/// and only a greedy one-to-one replacement (DE) lets the stagnation count grow.
PlannerSpec explore_base(ExploreKind e) {
  PlannerSpec s = base();
  s.explore = e;
  if (e == ExploreKind::Cinf) {
    s.exploit = ExploitKind::DeRand1;
    s.selection = SelectionKind::Tournament;
    s.selection_param = 0;  // uniform random base vectors
  }
  return s;
}

TEST(GenomeFieldsExplore, Explore) {
  // Under DE/rand/1: CINF acts only under greedy one-to-one replacement (under
  // the GA's generational replacement it equals Explore = none, see below).
  PlannerSpec s = explore_base(ExploreKind::Cinf);
  expect_all_distinct("Explore", 8, [&](int v) {
    s.explore = static_cast<ExploreKind>(v);
    return s;
  });
}

TEST(GenomeFieldsExplore, CinfNeedsGreedyReplacement) {
  // docs/operators-sort-explore.md: "Under generational or always-replace
  // schemes, CUU stays 0 and CINF changes nothing."
  PlannerSpec s = base();
  s.explore = ExploreKind::Cinf;
  const Signature cinf = run(s);
  s.explore = ExploreKind::None;
  EXPECT_EQ(cinf, run(s));
}

TEST(GenomeFieldsExplore, ExploreParamUnderEveryOperator) {
  for (int k = 0; k < 7; ++k) {
    SCOPED_TRACE("Explore=" + std::to_string(k));
    PlannerSpec s = explore_base(static_cast<ExploreKind>(k));
    expect_all_distinct("Explore_param", 4, [&](int v) {
      s.explore_param = u8(v);
      return s;
    });
  }
}

TEST(GenomeFieldsExplore, InferUnderEveryOperator) {
  for (int k = 0; k < 7; ++k) {
    SCOPED_TRACE("Explore=" + std::to_string(k));
    PlannerSpec s = explore_base(static_cast<ExploreKind>(k));
    expect_all_distinct("Infer", 2, [&](int v) {
      s.infer = v == 1;
      return s;
    });
  }
}

// ---- ending criterion ------------------------------------------------------

TEST(GenomeFieldsEnd, GenerationLimitsFollowTheTable) {
  const int table[8] = {20, 40, 60, 80, 100, 150, 200, 500};
  PlannerSpec s = base();
  s.individuals = 0;  // 5: 500 generations stay cheap
  s.end = EndKind::Generations;
  for (int v = 0; v < 8; ++v) {
    s.end_param = u8(v);
    EXPECT_EQ(generation_limit(s), table[v]);
    Planner p(s, default_cost(), 7);
    p.run();
    EXPECT_EQ(p.status(), PlanStatus::Generations) << "End_param=" << v;
    EXPECT_EQ(p.generation(), table[v]) << "End_param=" << v;
  }
}

TEST(GenomeFieldsEnd, TimeLimitsAreReached) {
  const double table[8] = {0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5};
  PlannerSpec s = base();
  s.end = EndKind::Time;
  for (int v = 0; v < 8; ++v) {
    s.end_param = u8(v);
    EXPECT_DOUBLE_EQ(time_limit_s(s), table[v]);
    Planner p(s, default_cost(), 7);
    p.run();
    EXPECT_EQ(p.status(), PlanStatus::Time) << "End_param=" << v;
    // Wall time: a loaded machine may use up 2 ms before the first
    // generation, so only the stop itself is checked here; the model-clock test
    // below checks the behaviour of every limit deterministically.
    EXPECT_GE(p.elapsed_s(), table[v]) << "End_param=" << v;
  }
}

TEST(GenomeFieldsEnd, TimeLimitsUnderTheModelClock) {
  // The model clock measures the work done, not the wall: the runs are
  // deterministic, so every time limit must give its own run.
  PlannerSpec s = base();
  s.individuals = 0;  // 5: many generations within 2 ms of model time
  s.end = EndKind::Time;
  std::vector<Signature> out;
  for (int v = 0; v < 8; ++v) {
    s.end_param = u8(v);
    Planner p(s, default_cost(), 7, ClockKind::Model);
    p.run();
    EXPECT_EQ(p.status(), PlanStatus::Time) << "End_param=" << v;
    EXPECT_GE(p.clock_s(), time_limit_s(s)) << "End_param=" << v;
    Signature sig{p.best().genes, p.evaluations(), p.generation()};
    for (const auto& pop : p.populations())
      for (const auto& ind : pop) sig.genes.insert(sig.genes.end(), ind.genes.begin(), ind.genes.end());
    out.push_back(sig);
    if (v > 0) {
      EXPECT_GT(out[v].generation, out[v - 1].generation) << "End_param=" << v;
    }
  }
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) EXPECT_FALSE(out[i] == out[j]) << "End_param=" << i << " and " << j;
}

TEST(GenomeFieldsEnd, EndKindChangesTheRun) {
  // The same End_param read as a generation count or as a running time: the
  // run stops on the one or on the other, and says so.
  for (int v : {0, 3}) {
    PlannerSpec s = base();
    s.end_param = u8(v);
    s.end = EndKind::Generations;
    Planner g(s, default_cost(), 7);
    g.run();
    s.end = EndKind::Time;
    Planner t(s, default_cost(), 7);
    t.run();
    EXPECT_EQ(g.status(), PlanStatus::Generations) << "End_param=" << v;
    EXPECT_EQ(g.generation(), generation_limit(s)) << "End_param=" << v;
    EXPECT_EQ(t.status(), PlanStatus::Time) << "End_param=" << v;
    EXPECT_GE(t.elapsed_s(), time_limit_s(s)) << "End_param=" << v;
  }
}

// ---- the genome's encoding ---------------------------------------------------

PlannerSpec random_spec(Rng& rng) {
  auto pick = [&](int n) { return static_cast<int>(rng.below(static_cast<std::uint64_t>(n))); };
  PlannerSpec s;
  s.control_points = static_cast<ControlPointRule>(pick(4));
  s.populations = u8(pick(4));
  s.individuals = u8(pick(8));
  s.division = static_cast<Division>(pick(4));
  s.smoother = static_cast<SmootherKind>(pick(4));
  s.sort = static_cast<SortKind>(pick(4));
  s.sort_param = u8(pick(8));
  s.elitism = u8(pick(4));
  s.rank = static_cast<RankKind>(pick(4));
  s.selection = static_cast<SelectionKind>(pick(4));
  s.selection_param = u8(pick(4));
  s.exploit = static_cast<ExploitKind>(pick(8));
  s.exploit_param = u8(pick(4));
  s.twins = pick(2) == 1;
  s.explore = static_cast<ExploreKind>(pick(8));
  s.explore_param = u8(pick(4));
  s.infer = pick(2) == 1;
  s.end = static_cast<EndKind>(pick(2));
  s.end_param = u8(pick(8));
  s.premature = static_cast<PrematureKind>(pick(4));
  s.premature_param = u8(pick(4));
  s.similar = static_cast<SimilarAction>(pick(4));
  s.similar_param = u8(pick(4));
  s.restart = pick(2) == 1;
  s.cellular = pick(2) == 1;
  s.injection = u8(pick(4));
  s.repair = static_cast<RepairKind>(pick(4));
  s.migration = u8(pick(4));
  s.antibody = u8(pick(4));
  s.forbid_clones = pick(2) == 1;
  s.decay = u8(pick(4));
  s.pfih = u8(pick(8));
  return s;
}

TEST(GenomeFieldsEncoding, DecodeEncodeRoundTrip) {
  Rng rng(20261213);
  for (int i = 0; i < 10000; ++i) {
    const PlannerSpec s = random_spec(rng);
    ASSERT_TRUE(encodable(s)) << i;
    const std::uint64_t g = encode(s);
    ASSERT_TRUE(decode(g) == s) << "spec " << i << " encodes to " << genome_to_hex(g);
  }
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t g = rng.next();
    ASSERT_EQ(encode(decode(g)), g) << genome_to_hex(g);
  }
}

}  // namespace
}  // namespace evoprog
