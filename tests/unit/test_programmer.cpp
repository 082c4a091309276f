// The Evolutionary Programmer: eq. F_EP, the rank rescaling, the E_t removal,
// the genome operators, determinism across threads, and checkpoint resume.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <bit>
#include <chrono>
#include <functional>
#include <thread>

#include "evoprog/core/error.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {
namespace {

TEST(Programmer, FitnessOfEquationFEp) {
  ProgrammerOptions o;
  o.w1 = 0.7, o.w2 = 0.3, o.expected_time_s = 0.02;
  // 1 / (0.7·2 + 0.3·0.01/0.02) = 1 / 1.55
  EXPECT_DOUBLE_EQ(f_ep(2.0, 0.01, o), 1.0 / 1.55);
  EXPECT_GT(f_ep(1.0, 0.01, o), f_ep(2.0, 0.01, o));  // better paths score higher
  EXPECT_GT(f_ep(1.0, 0.01, o), f_ep(1.0, 0.04, o));  // faster planners score higher
}

TEST(Programmer, RankRescalingRunsFrom1Point2To0Point8) {
  EXPECT_DOUBLE_EQ(rank_score(0, 11), 1.2);
  EXPECT_DOUBLE_EQ(rank_score(10, 11), 0.8);
  EXPECT_DOUBLE_EQ(rank_score(5, 11), 1.0);
  EXPECT_DOUBLE_EQ(rank_score(0, 1), 1.2);
}

TEST(Programmer, SlowGenomesAreRemovedAtTheLaterStage) {
  ProgrammerOptions o;
  o.expected_time_s = 0.01;
  o.later_stage = 0.5;
  std::vector<GenomeScore> s(3);
  s[0].f_ep = 3, s[0].time_s = 0.05;  // best but too slow
  s[1].f_ep = 2, s[1].time_s = 0.005;
  s[2].f_ep = 1, s[2].time_s = 0.002;
  const auto early = breeding_weights(s, 0.2, o);
  EXPECT_DOUBLE_EQ(early[0], 1.2);
  EXPECT_DOUBLE_EQ(early[1], 1.0);
  EXPECT_DOUBLE_EQ(early[2], 0.8);
  const auto late = breeding_weights(s, 0.6, o);
  EXPECT_DOUBLE_EQ(late[0], 0.0);
  EXPECT_DOUBLE_EQ(late[1], 1.0);
  EXPECT_DOUBLE_EQ(late[2], 0.8);
  for (auto& x : s) x.time_s = 1;  // all too slow: the ranking alone decides
  const auto all = breeding_weights(s, 0.9, o);
  EXPECT_DOUBLE_EQ(all[0], 1.2);
}

TEST(Programmer, CrossoverTakesWholeFieldsAndMutationFlipsBits) {
  Rng rng(1);
  const std::uint64_t a = 0, b = ~std::uint64_t{0};
  for (int t = 0; t < 100; ++t) {
    const std::uint64_t c = crossover_genomes(a, b, rng);
    for (const auto& f : genome_fields()) {
      const unsigned v = field_value(c, f);
      EXPECT_TRUE(v == 0 || v == (1u << f.bits) - 1) << f.token;  // a field comes whole from one parent
    }
  }
  EXPECT_EQ(mutate_genome(0x1234, 0.0, rng), 0x1234u);
  EXPECT_EQ(mutate_genome(0x1234, 1.0, rng), ~std::uint64_t{0x1234});
  int flips = 0;
  for (int t = 0; t < 1000; ++t) flips += std::popcount(mutate_genome(0, 1.0 / 64, rng));
  EXPECT_NEAR(flips / 1000.0, 1.0, 0.2);
}

std::vector<std::shared_ptr<const CostModel>> missions() { return testing::default_missions(); }
ProgrammerOptions small() { return testing::small_evolution(5, 11); }

TEST(Programmer, SameSeedSameGenomeWithOneOrTwoThreads) {
  const ProgrammerOptions o = small();
  auto e1 = make_thread_evaluator(missions(), o, 1);
  auto e2 = make_thread_evaluator(missions(), o, 2);
  auto es = make_serial_evaluator(missions(), o);
  Programmer p1(o, *e1), p2(o, *e2), ps(o, *es);
  p1.run();
  p2.run();
  ps.run();
  EXPECT_EQ(p1.best(), p2.best());
  EXPECT_EQ(p1.best(), ps.best());
  EXPECT_EQ(p1.cluster(), p2.cluster());
  EXPECT_EQ(p1.best_score().f_ep, p2.best_score().f_ep);
  EXPECT_EQ(p1.generation(), 3);
  EXPECT_EQ(p1.log().size(), 4u);
  // The on-board planner was in the initial cluster; the best is at least as good as it.
  EXPECT_GE(p1.best_score().f_ep, p1.log().front().best_f_ep);
}

TEST(Programmer, ResumedFromAStateEndsWithTheSameGenome) {
  const ProgrammerOptions o = small();
  auto ev = make_thread_evaluator(missions(), o, 2);
  Programmer whole(o, *ev);
  whole.run();
  Programmer first(o, *ev);
  first.start();
  first.step();
  const std::string state = first.save_state();
  Programmer resumed(o, *ev);
  resumed.load_state(state);
  EXPECT_EQ(resumed.generation(), 1);
  resumed.run();
  EXPECT_EQ(resumed.best(), whole.best());
  EXPECT_EQ(resumed.cluster(), whole.cluster());
  // A checkpoint of other settings is refused.
  ProgrammerOptions other = o;
  other.seed = 12;
  Programmer wrong(other, *ev);
  EXPECT_THROW(wrong.load_state(state), ConfigError);
  other = o;
  other.resample_rounds = o.resample_rounds + 1;
  Programmer other_resampling(other, *ev);
  EXPECT_THROW(other_resampling.load_state(state), ConfigError);
  EXPECT_THROW(wrong.load_state("{not json"), InputError);
}

RunOutcome outcome(double fitness, double climb, bool success, double time_s, long evaluations) {
  RunOutcome r;
  r.eval.fitness = fitness;
  r.eval.g.climb = climb;
  r.eval.success = success;
  r.time_s = time_s;
  r.evaluations = evaluations;
  return r;
}

TEST(Programmer, MergedScoresEqualTheScoreOfAllRuns) {
  ProgrammerOptions o;
  const std::vector<RunOutcome> a{outcome(2.0, 0.0, true, 0.004, 100), outcome(3.0, 0.5, false, 0.006, 200)};
  const std::vector<RunOutcome> b{outcome(1.5, 0.0, true, 0.010, 300)};
  std::vector<RunOutcome> all = a;
  all.insert(all.end(), b.begin(), b.end());
  const GenomeScore m = merge_scores(aggregate_runs(a, o), aggregate_runs(b, o), o);
  const GenomeScore w = aggregate_runs(all, o);
  EXPECT_EQ(m.runs, 3);
  EXPECT_EQ(m.evaluations, 600);
  EXPECT_NEAR(m.success, 2.0 / 3, 1e-12);
  EXPECT_NEAR(m.fitness, w.fitness, 1e-12);
  EXPECT_NEAR(m.raw_fitness, w.raw_fitness, 1e-12);
  EXPECT_NEAR(m.violation, w.violation, 1e-12);
  EXPECT_NEAR(m.time_s, w.time_s, 1e-12);
  EXPECT_NEAR(m.f_ep, w.f_ep, 1e-12);
  EXPECT_EQ(merge_scores(GenomeScore{}, w, o).f_ep, w.f_ep);
}

/// Scores without planning: genome 1 is lucky (a perfect score on the seeds
/// of its first block, a failure on every other block); every other genome
/// scores the same middling F on any seeds.
class LuckEvaluator final : public GenomeEvaluator {
 public:
  explicit LuckEvaluator(ProgrammerOptions o) : opt_(o) {}
  using GenomeEvaluator::evaluate;
  void evaluate(const std::vector<std::uint64_t>& genomes, const std::vector<std::uint64_t>& seed_bases, int repeats,
                std::vector<GenomeScore>& out) override {
    out.clear();
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      const std::uint64_t g = genomes[i];
      const bool lucky_block = g == 1 && seed_bases[i] == opt_.seed;
      std::vector<RunOutcome> runs;
      for (int r = 0; r < repeats; ++r)
        runs.push_back(g == 1 ? outcome(lucky_block ? 1.0 : 4.0, 0, lucky_block, 0.001, 10)
                              : outcome(3.0, 0, true, 0.001, 10));
      out.push_back(aggregate_runs(runs, opt_));
      ++calls;
    }
  }
  std::string name() const override { return "luck"; }
  void set_model_rates(const ModelRates& rates) override { opt_.model_rates = rates; }
  int calls = 0;

 private:
  ProgrammerOptions opt_;
};

TEST(Programmer, ResamplingUnmasksALuckyGenome) {
  ProgrammerOptions o = small();
  o.onboard = 1;
  o.resample_top = 2, o.resample_rounds = 3;
  LuckEvaluator ev(o);
  Programmer p(o, ev);
  p.start();
  // Its first block made genome 1 the best; one more block showed its failures.
  EXPECT_NE(p.best(), 1u);
  EXPECT_LT(p.score_of(1).success, 1.0);
  EXPECT_EQ(p.score_of(1).runs, 2 * o.repeats);
  // The best genome holds its place over all its blocks: 1 + 3 rounds.
  EXPECT_EQ(p.score_of(p.best()).runs, 4 * o.repeats);
  EXPECT_NEAR(p.best_score().fitness, 3.0, 1e-12);
  // Without resampling the lucky genome is reported.
  ProgrammerOptions no = o;
  no.resample_top = 0;
  LuckEvaluator ev0(no);
  Programmer p0(no, ev0);
  p0.start();
  EXPECT_EQ(p0.best(), 1u);
  EXPECT_EQ(p0.score_of(1).runs, o.repeats);
  EXPECT_LT(ev0.calls, ev.calls);
}

TEST(Programmer, BadSettingsAreClearErrors) {
  auto ev = make_serial_evaluator(missions(), small());
  ProgrammerOptions o = small();
  o.w1 = 0.5, o.w2 = 0.2;
  EXPECT_THROW(Programmer(o, *ev), ConfigError);
  o = small();
  o.cluster = 1;
  EXPECT_THROW(Programmer(o, *ev), ConfigError);
  o = small();
  o.expected_time_s = 0;
  EXPECT_THROW(Programmer(o, *ev), ConfigError);
  o = small();
  o.resample_rounds = -1;
  EXPECT_THROW(Programmer(o, *ev), ConfigError);
}

}  // namespace
}  // namespace evoprog

namespace evoprog {
namespace {

/// Scores without planning (F from a hash of the genome) and records every
/// genome it is given with its seed base; `time_of(F)` gives a run's time
/// (1 ms unless said); a genome fails every run on the seed bases where
/// `fails(genome, seed_base)` says so (F 4).
class RecordingEvaluator final : public GenomeEvaluator {
 public:
  explicit RecordingEvaluator(ProgrammerOptions o, std::function<double(double)> time_of = {})
      : opt_(o), time_of_(std::move(time_of)) {}
  using GenomeEvaluator::evaluate;
  void evaluate(const std::vector<std::uint64_t>& genomes, const std::vector<std::uint64_t>& seed_bases, int repeats,
                std::vector<GenomeScore>& out) override {
    out.clear();
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      const std::uint64_t g = genomes[i];
      seen.push_back(g);
      seeds.push_back(seed_bases[i]);
      const bool failed = fails && fails(g, seed_bases[i]);
      const double f = failed ? 4.0 : 1.0 + static_cast<double>((g * 0x9E3779B97F4A7C15ULL) >> 40) / (1 << 24);
      const double t = time_of_ ? time_of_(f) : 0.001;
      std::vector<RunOutcome> runs;
      for (int r = 0; r < repeats * missions; ++r) runs.push_back(outcome(f, 0, !failed, t, 10));
      out.push_back(aggregate_runs(runs, opt_));
      repeats_seen.push_back(repeats);
      if (sleep_runs) std::this_thread::sleep_for(std::chrono::duration<double>(t * repeats * missions));
    }
  }
  std::string name() const override { return "recording"; }
  void set_model_rates(const ModelRates& rates) override { opt_.model_rates = rates; }
  int missions = 1;         ///< every genome runs `repeats` times on each of them
  bool sleep_runs = false;  ///< take as long in wall time as the runs it reports
  std::vector<std::uint64_t> seen, seeds;
  std::vector<int> repeats_seen;
  std::function<bool(std::uint64_t genome, std::uint64_t seed_base)> fails;

 private:
  ProgrammerOptions opt_;
  std::function<double(double)> time_of_;
};

TEST(Programmer, FixedFieldsAreHeldInEveryGenome) {
  const FixedFields fixed = parse_fixed_fields({"#P=0", "#I=3", "End=0", "End_param=4", "Cv=1"});
  EXPECT_EQ(fixed_fields_text(fixed), "#P=0, #I=3, Cv=1, End=0, End_param=4");
  for (const bool hold : {true, false}) {
    ProgrammerOptions o = small();
    o.generations = 12;
    o.mutation_rate = 0.2;  // many flips: a field that is not held changes
    if (hold) o.fixed = fixed;
    RecordingEvaluator ev(o);
    Programmer p(o, ev);
    p.run();
    p.finalize(3, 2);
    ASSERT_GT(ev.seen.size(), 20u);
    int kept = 0;
    for (const std::uint64_t g : ev.seen) kept += (g & fixed.mask) == fixed.bits ? 1 : 0;
    if (hold) {
      EXPECT_EQ(kept, static_cast<int>(ev.seen.size()));
      const PlannerSpec s = decode(p.best());
      EXPECT_EQ(population_size(s), 40);
      EXPECT_EQ(population_count(s), 1);
      EXPECT_EQ(generation_limit(s), 100);
    } else {
      EXPECT_LT(kept, static_cast<int>(ev.seen.size()) / 2);  // the check above could fail
    }
  }
}

TEST(Programmer, FinalizeEstimateCostsTheFinalistsAtTheirOwnRunTime) {
  // The budget keeps finalize()'s time in reserve. An estimate from the mean
  // run time of the whole evolution undercounted it when the finalists were
  // slow: a 60 s `bench` evolution stopped at 25 s and re-scored for minutes.
  ProgrammerOptions o = small();
  o.generations = 3;
  o.w1 = 1, o.w2 = 0;  // F_EP by fitness alone, so that the finalists are the slow genomes
  o.final_candidates = 3;
  o.final_repeats = 4;
  o.final_race = 2, o.final_race_repeats = 10;
  // The better half of the genomes (F below 1.5) runs 20 times longer:
  // EP's finalists are often its slowest planners.
  RecordingEvaluator ev(o, [](double f) { return f < 1.5 ? 0.02 : 0.001; });
  Programmer p(o, ev);
  p.run();
  const std::vector<std::uint64_t> all = p.top_genomes(1 << 20), top = p.top_genomes(o.final_candidates);
  ASSERT_EQ(top.size(), 3u);
  long runs = 0;
  double work = 0, finalists = 0;
  for (const std::uint64_t g : all) runs += p.score_of(g).runs, work += p.score_of(g).runs * p.score_of(g).time_s;
  for (const std::uint64_t g : top) {
    EXPECT_DOUBLE_EQ(p.score_of(g).time_s, 0.02);  // the finalists are the slow ones
    finalists += p.score_of(g).time_s;
  }
  const double elapsed = 2.0, per_genome = o.final_repeats * 1.0;  // one mission
  // The race: the two best by the evolution's score stand in for the racers.
  const double race = (p.score_of(top[0]).time_s + p.score_of(top[1]).time_s) * o.final_race_repeats;
  EXPECT_NEAR(p.finalize_estimate_s(elapsed), (finalists * per_genome + race) * elapsed / work, 1e-12);
  // Well above what the mean run time of the evolution predicts.
  EXPECT_GT(p.finalize_estimate_s(elapsed), 1.3 * elapsed / static_cast<double>(runs) * 3 * per_genome);
}

TEST(Programmer, ARunIsCutInsideAGenerationAtTwiceTheRunLimit) {
  // 10 populations of 600, 500 generations, greedy repair: its initial
  // populations alone are worth more model time than twice the run limit of
  // E_t = 0.5 ms (5 E_t = 2.5 ms), which is checked only between generations.
  ProgrammerOptions o = small();
  o.expected_time_s = 0.0005;
  const std::uint64_t big = 0x3e00000007000400ULL;
  ASSERT_EQ(population_count(decode(big)) * population_size(decode(big)), 6000);
  const RunOutcome r = run_genome(big, missions()[0], 0, o.seed, 0, o);
  EXPECT_LE(r.time_s, 2 * 5 * o.expected_time_s * 1.05);  // 8 evaluations between two reads of the clock
  EXPECT_GT(r.time_s, 2 * 5 * o.expected_time_s);
  EXPECT_LT(r.evaluations, 6000);  // cut while building the initial populations
  // Under measured time (TimeMode::Measured) no model cap applies: the same run
  // evaluates every initial individual (its generations are bounded by the run limit).
  ProgrammerOptions w = o;
  w.time = TimeMode::Measured;
  w.expected_time_s = 1e-6;
  EXPECT_GE(run_genome(big, missions()[0], 0, w.seed, 0, w).evaluations, 6000);
}

TEST(Programmer, FinalizeStopsAtTheBudget) {
  // A budget already spent: the first chunk of finalists is re-scored, the
  // rest are left out and the best re-scored one wins (no race of one);
  // without a budget every finalist is re-scored and the four race.
  for (const bool budget : {true, false}) {
    ProgrammerOptions o = small();
    o.generations = 2;
    o.budget_s = budget ? 1e-9 : 0.0;
    RecordingEvaluator ev(o);
    Programmer p(o, ev);
    p.run();
    const std::size_t before = ev.seen.size();
    std::vector<std::pair<int, int>> done;
    const auto [best, score] = p.finalize(
        4, 2, [&](int d, int t) { done.emplace_back(d, t); }, 1);
    EXPECT_EQ(ev.seen.size() - before, budget ? 1u : 8u);
    // Progress in runs per mission: 2 per finalist, then final_race_repeats
    // per racer, one racer at a time; the total is that of the work planned.
    const int r = o.final_race_repeats;
    using Steps = std::vector<std::pair<int, int>>;
    const int total = 8 + 4 * r;
    Steps expected{{2, total}};
    if (!budget) {
      expected = {{2, total}, {4, total}, {6, total}, {8, total}};
      for (int racer = 1; racer <= 4; ++racer) expected.emplace_back(8 + racer * r, total);
    }
    EXPECT_EQ(done, expected);
    EXPECT_EQ(score.runs, budget ? 2 : 2 + o.final_race_repeats);
    if (budget) {
      EXPECT_EQ(best, p.top_genomes(1)[0]);
    }
  }
}

TEST(Programmer, AShortBudgetLeavesOutFinalistsBeforeItShortensTheRace) {
  // Every finalist's re-scoring and every racer's race take 0.2 s of wall
  // time (two runs of 0.1 s); 1.1 s are left. The re-scoring stops once the
  // next finalist would leave the two racers less than their 0.4 s (after
  // three finalists, at 0.6 s), and the race runs in full. Re-scoring until
  // the budget alone (five finalists, to 1.0 s) would leave no time to race.
  ProgrammerOptions o = small();
  o.generations = 1, o.budget_s = 1.1;
  o.final_race = 2, o.final_race_repeats = 2;
  RecordingEvaluator ev(o, [](double) { return 0.1; });
  Programmer p(o, ev);
  p.run();
  ev.sleep_runs = true;
  const std::size_t before = ev.seen.size();
  const auto [best, score] = p.finalize(8, 2, {}, 1);
  int rescored = 0, raced = 0;
  for (std::size_t i = before; i < ev.seen.size(); ++i) {
    rescored += ev.seeds[i] == p.rescore_seed() ? 1 : 0;
    raced += ev.seeds[i] == p.race_seed() ? 1 : 0;
  }
  EXPECT_GE(rescored, 2);
  EXPECT_LE(rescored, 4);
  EXPECT_EQ(raced, 2);
  EXPECT_EQ(score.runs, 2 + 2);
}

TEST(Programmer, TheRaceSpreadsItsRunsOverTheMissions) {
  // 100 race runs over 30 missions: 4 per mission (at least one each), not
  // 100 per mission; with one mission, all 100 on it.
  for (const int missions : {30, 1}) {
    ProgrammerOptions o = small();
    o.generations = 1, o.final_race = 2, o.final_race_repeats = 100;
    RecordingEvaluator ev(o);
    ev.missions = missions;
    Programmer p(o, ev);
    p.run();
    const std::size_t before = ev.repeats_seen.size();
    const auto [best, score] = p.finalize(3, 2);
    const int per_mission = missions == 30 ? 4 : 100;
    EXPECT_EQ(std::vector<int>(ev.repeats_seen.begin() + static_cast<long>(before), ev.repeats_seen.end()),
              std::vector<int>({2, 2, 2, per_mission, per_mission}));
    EXPECT_EQ(score.runs, (2 + per_mission) * missions);
  }
}

TEST(Programmer, TheRaceUnmasksAFinalistLuckyOnItsRescoringSeeds) {
  for (const int race : {3, 0}) {
    ProgrammerOptions o = small();
    o.final_race = race, o.final_race_repeats = 20;
    RecordingEvaluator ev(o);
    Programmer p(o, ev);
    p.run();
    const std::vector<std::uint64_t> top = p.top_genomes(5);
    ASSERT_EQ(top.size(), 5u);
    // The best of the evolution and of the re-scoring fails on the race's seeds.
    ev.fails = [&](std::uint64_t g, std::uint64_t seed_base) { return g == top[0] && seed_base == p.race_seed(); };
    const std::size_t before = ev.seen.size();
    const auto [best, score] = p.finalize(5, 6);
    std::vector<std::uint64_t> raced;
    for (std::size_t i = before; i < ev.seen.size(); ++i)
      if (ev.seeds[i] == p.race_seed()) raced.push_back(ev.seen[i]);
    if (race > 0) {
      // The three best re-scored finalists raced, on the race's seeds; the
      // lucky one failed there, and the second best wins on all its 26 runs.
      EXPECT_EQ(raced, std::vector<std::uint64_t>(top.begin(), top.begin() + 3));
      EXPECT_EQ(best, top[1]);
      EXPECT_EQ(score.runs, 6 + 20);
      EXPECT_EQ(score.success, 1.0);
    } else {
      EXPECT_TRUE(raced.empty());
      EXPECT_EQ(best, top[0]);
      EXPECT_EQ(score.runs, 6);
    }
  }
}

TEST(Programmer, FixedFieldErrorsNameTheItem) {
  EXPECT_THROW(parse_fixed_fields({"#I"}), ConfigError);
  try {
    parse_fixed_fields({"#I=8"});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("#I=8"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("0..7"), std::string::npos);
  }
  EXPECT_THROW(parse_fixed_fields({"Nope=1"}), ConfigError);
  EXPECT_THROW(parse_fixed_fields({"#I=-1"}), ConfigError);
  EXPECT_THROW(parse_fixed_fields({"#I=2x"}), ConfigError);
  EXPECT_EQ(parse_fixed_fields({"#I=3", "#I=4"}).bits, parse_fixed_fields({"#I=4"}).bits);
}

}  // namespace
}  // namespace evoprog

namespace evoprog {
namespace {

TEST(Programmer, FixedFieldValuesAreThoseGenomeExplainPrints) {
  // Each field held at each of its values reads back as that value.
  const auto& fields = genome_fields();
  for (const auto& f : fields)
    for (unsigned v = 0; v < (1u << f.bits); ++v) {
      const FixedFields x = parse_fixed_fields({std::string(f.token) + "=" + std::to_string(v)});
      EXPECT_EQ(field_value(x.apply(0), f), v) << f.token;
      EXPECT_EQ(field_value(x.apply(~std::uint64_t{0}), f), v) << f.token;
    }
  EXPECT_EQ(population_size(decode(parse_fixed_fields({"#I=3"}).apply(0x0123456789abcdefULL))), 40);
}

}  // namespace
}  // namespace evoprog
