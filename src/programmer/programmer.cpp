// The Evolutionary Programmer's outer GA (paper section IV: Fitness,
// Generations, Terminate Conditions and Output). Choices: docs/programmer.md.
#include "evoprog/programmer/programmer.hpp"

#include <fmt/format.h>

#include <time.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>

#include "evoprog/core/error.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/scenario/io.hpp"
#include "evoprog/search/deadline.hpp"

namespace evoprog {

namespace {
double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
/// CPU time of the calling thread (the paper's F_t; other threads' work excluded).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

std::uint64_t job_seed(std::uint64_t master, std::uint64_t genome, int mission, int repetition) {
  return derive_seed(master, {genome, static_cast<std::uint64_t>(mission), static_cast<std::uint64_t>(repetition)});
}

StopCondition run_limit(const ProgrammerOptions& opt) {
  StopCondition limit = opt.planner_limit;
  if (!(limit.max_seconds > 0)) limit.max_seconds = 5.0 * opt.expected_time_s;
  limit.seconds_hold = true;  // the evolved planner's wall-time promise (docs/programmer.md "The run limit")
  return limit;
}

ClockKind run_clock(const ProgrammerOptions& opt) {
  return opt.time == TimeMode::Model ? ClockKind::Model : ClockKind::Wall;
}

double f_ep(double fitness, double time_s, const ProgrammerOptions& opt) {
  const double d = opt.w1 * fitness + opt.w2 * time_s / opt.expected_time_s;
  return d > 0 ? 1.0 / d : 1e12;
}

double rank_score(int rank, int n) {
  if (n <= 1) return 1.2;
  return 1.2 - 0.4 * static_cast<double>(rank) / (n - 1);
}

std::vector<double> breeding_weights(const std::vector<GenomeScore>& scores, double progress,
                                     const ProgrammerOptions& opt) {
  const int n = static_cast<int>(scores.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores[a].f_ep > scores[b].f_ep; });
  std::vector<double> weight(n, 0.0);
  int kept = 0;
  for (int r = 0; r < n; ++r) {
    const int i = order[r];
    const bool removed = progress >= opt.later_stage && scores[i].time_s > opt.expected_time_s;
    weight[i] = removed ? 0.0 : rank_score(r, n);
    kept += removed ? 0 : 1;
  }
  if (kept == 0)  // every genome too slow: fall back to the ranking alone
    for (int r = 0; r < n; ++r) weight[order[r]] = rank_score(r, n);
  return weight;
}

std::uint64_t crossover_genomes(std::uint64_t a, std::uint64_t b, Rng& rng) {
  // Uniform crossover over the genome's fields: a child takes every field
  // (a whole operator choice with its parameter bits) from one parent.
  std::uint64_t child = 0;
  for (const auto& f : genome_fields()) {
    const int shift = 64 - f.first_bit - f.bits;
    const std::uint64_t mask = ((std::uint64_t{1} << f.bits) - 1) << shift;
    child |= (rng.chance(0.5) ? a : b) & mask;
  }
  return child;
}

std::uint64_t mutate_genome(std::uint64_t g, double rate, Rng& rng) {
  for (int bit = 0; bit < 64; ++bit)
    if (rng.chance(rate)) g ^= std::uint64_t{1} << bit;
  return g;
}

/// Added to F for a run whose path is not a success: more than the F of any
/// path that succeeds on the paper's maps (2-10), so that success comes first,
/// as in the paper's comparison (docs/programmer.md).
constexpr double kFailurePenalty = 20.0;

/// The run limit is checked between generations; a genome whose one
/// generation is a large multiple of it (ten populations of 600, hundreds of
/// waypoints) would overshoot it many times over and hold up a whole cluster.
/// Under the model clock its run is cut inside the generation at this many
/// run limits of model time (docs/programmer.md, "The run limit").
constexpr double kRunCapFactor = 2.0;
// The fewest runs per racer (over all missions) of a race shortened by the budget (Programmer::finalize).
constexpr int kMinRaceRepeats = 10;

RunOutcome run_genome(std::uint64_t genome, const std::shared_ptr<const CostModel>& mission, int mission_index,
                      std::uint64_t seed_base, int repetition, const ProgrammerOptions& opt) {
  const double c0 = thread_cpu_s();
  const PlannerSpec spec = decode(genome);
  const StopCondition limit = run_limit(opt);
  const Deadline cap =
      opt.time == TimeMode::Model ? Deadline{}.with_model_cap(kRunCapFactor * limit.max_seconds) : Deadline{};
  Planner p(spec, mission, job_seed(seed_base, genome, mission_index, repetition), run_clock(opt), std::nullopt, cap);
  p.set_model_rates(opt.model_rates);
  p.run(limit);
  const double cpu = thread_cpu_s() - c0;
  return {p.best().eval, opt.time == TimeMode::Model ? p.model_time_s() : cpu, p.evaluations()};
}

GenomeScore aggregate_runs(const std::vector<RunOutcome>& runs, const ProgrammerOptions& opt) {
  GenomeScore s;
  for (const RunOutcome& r : runs) {
    const Evaluation& e = r.eval;
    const double v = e.g.total();
    // The quality of a run: F, plus the constraint violations, plus a fixed
    // penalty when the path is not a success (docs/programmer.md).
    s.fitness += e.fitness + 10.0 * v + (e.success ? 0.0 : kFailurePenalty);
    s.raw_fitness += e.fitness;
    s.violation += v;
    s.success += e.success ? 1 : 0;
    s.time_s += r.time_s;
    s.evaluations += r.evaluations;
    ++s.runs;
  }
  const double n = std::max(1, s.runs);
  s.fitness /= n, s.raw_fitness /= n, s.violation /= n, s.success /= n, s.time_s /= n;
  s.f_ep = f_ep(s.fitness, s.time_s, opt);
  return s;
}

GenomeScore merge_scores(const GenomeScore& a, const GenomeScore& b, const ProgrammerOptions& opt) {
  if (a.runs == 0) return b;
  if (b.runs == 0) return a;
  GenomeScore s;
  s.runs = a.runs + b.runs;
  const double wa = static_cast<double>(a.runs) / s.runs, wb = static_cast<double>(b.runs) / s.runs;
  s.fitness = wa * a.fitness + wb * b.fitness;
  s.raw_fitness = wa * a.raw_fitness + wb * b.raw_fitness;
  s.violation = wa * a.violation + wb * b.violation;
  s.success = wa * a.success + wb * b.success;
  s.time_s = wa * a.time_s + wb * b.time_s;
  s.evaluations = a.evaluations + b.evaluations;
  s.f_ep = f_ep(s.fitness, s.time_s, opt);
  return s;
}

double estimated_cost(std::uint64_t genome) {
  const PlannerSpec s = decode(genome);
  const double per = std::array{10.0, 5.0, 2.0, 1.0}[static_cast<int>(s.control_points) & 3];
  return population_count(s) * population_size(s) * (12.0 / per + 2.0);
}

GenomeScore score_genome(std::uint64_t genome, const std::vector<std::shared_ptr<const CostModel>>& missions,
                         std::uint64_t seed_base, int repeats, const ProgrammerOptions& opt) {
  std::vector<RunOutcome> runs;
  for (std::size_t k = 0; k < missions.size(); ++k)
    for (int r = 0; r < repeats; ++r)
      runs.push_back(run_genome(genome, missions[k], static_cast<int>(k), seed_base, r, opt));
  return aggregate_runs(runs, opt);
}

namespace {

class SerialEvaluator final : public GenomeEvaluator {
 public:
  SerialEvaluator(std::vector<std::shared_ptr<const CostModel>> m, ProgrammerOptions o)
      : missions_(std::move(m)), opt_(o) {}
  using GenomeEvaluator::evaluate;
  void evaluate(const std::vector<std::uint64_t>& g, const std::vector<std::uint64_t>& seeds, int repeats,
                std::vector<GenomeScore>& out) override {
    out.resize(g.size());
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!cancel_requested()) out[i] = score_genome(g[i], missions_, seeds.at(i), repeats, opt_);
  }
  std::string name() const override { return "serial"; }
  void set_model_rates(const ModelRates& rates) override { opt_.model_rates = rates; }

 private:
  std::vector<std::shared_ptr<const CostModel>> missions_;
  ProgrammerOptions opt_;
};

}  // namespace

std::unique_ptr<GenomeEvaluator> make_serial_evaluator(std::vector<std::shared_ptr<const CostModel>> missions,
                                                       ProgrammerOptions opt) {
  return std::make_unique<SerialEvaluator>(std::move(missions), opt);
}

Programmer::Programmer(ProgrammerOptions opt, GenomeEvaluator& evaluator)
    : opt_(opt), eval_(evaluator), rng_(derive_seed(opt.seed, {0x4550ULL})) {
  if (opt_.cluster < 2)
    throw ConfigError(fmt::format("cluster {}: the cluster needs at least 2 genomes", opt_.cluster));
  if (!(opt_.expected_time_s > 0))
    throw ConfigError(fmt::format("expected time {}: E_t must be positive", opt_.expected_time_s));
  if (opt_.w1 < 0 || opt_.w2 < 0 || std::abs(opt_.w1 + opt_.w2 - 1.0) > 1e-9)
    throw ConfigError(
        fmt::format("weights W1 = {}, W2 = {}: they must be non-negative and sum to 1", opt_.w1, opt_.w2));
  if (opt_.repeats < 1) throw ConfigError(fmt::format("repeats {}: at least one run per genome", opt_.repeats));
  if (opt_.resample_top < 0 || opt_.resample_rounds < 0)
    throw ConfigError(
        fmt::format("resample top {}, rounds {}: must be 0 or more", opt_.resample_top, opt_.resample_rounds));
  if (opt_.generations <= 0 && !(opt_.budget_s > 0))
    throw ConfigError("give a number of generations or a time budget, or both");
  t0_ = wall_now();
}

/// The state a generation changes, kept to restore it when the generation is interrupted.
struct ProgrammerSnapshot {
  std::array<std::uint64_t, 6> rng;
  int generation;
  std::vector<std::uint64_t> cluster;
  std::vector<GenomeScore> scores;
  std::map<std::uint64_t, GenomeScore> cache;
  std::uint64_t best;
  GenomeScore best_score;
  long evaluations;
  std::size_t log_size;
  bool started;
};

void Programmer::set_cancel(const std::atomic<bool>* flag) {
  cancel_ = flag;
  eval_.set_cancel(flag);
}

void Programmer::set_model_rates(const ModelRates& rates) {
  opt_.model_rates = rates;
  eval_.set_model_rates(rates);
}

bool Programmer::discard_if_cancelled(const ProgrammerSnapshot& b) {
  if (cancel_ == nullptr) return false;
  // Collective under MPI: every rank takes the same decision at the same point.
  if (!eval_.agree(cancel_->load())) return false;
  rng_.set_state(b.rng);
  generation_ = b.generation;
  cluster_ = b.cluster;
  scores_ = b.scores;
  cache_ = b.cache;
  best_ = b.best;
  best_score_ = b.best_score;
  evaluations_ = b.evaluations;
  log_.resize(b.log_size);
  started_ = b.started;
  interrupted_ = true;
  return true;
}

void Programmer::start() {
  if (started_) return;
  const ProgrammerSnapshot before{rng_.state(), generation_, cluster_,     scores_,     cache_,
                                  best_,        best_score_, evaluations_, log_.size(), started_};
  started_ = true;
  // The initial cluster: the on-board planner's genome and random genomes.
  cluster_.clear();
  cluster_.push_back(opt_.fixed.apply(opt_.onboard));
  while (static_cast<int>(cluster_.size()) < opt_.cluster) cluster_.push_back(opt_.fixed.apply(rng_.next()));
  score_cluster();
  if (discard_if_cancelled(before)) return;
  record();
}

void Programmer::score_cluster() {
  // Score every genome not seen before, as one batch (in parallel where the
  // evaluator is). A genome's score depends only on (seed, genome), so the
  // cache returns exactly what a new evaluation would (in Model time).
  std::vector<std::uint64_t> todo;
  for (std::uint64_t g : cluster_)
    if (!cache_.count(g) && std::find(todo.begin(), todo.end(), g) == todo.end()) todo.push_back(g);
  std::vector<GenomeScore> got;
  if (!todo.empty()) eval_.evaluate(todo, resample_seed(0), opt_.repeats, got);
  for (std::size_t i = 0; i < todo.size(); ++i) {
    cache_[todo[i]] = got[i];
    evaluations_ += got[i].evaluations;
  }
  resample();
  scores_.clear();
  for (std::uint64_t g : cluster_) scores_.push_back(cache_.at(g));
  // The best so far over every genome scored (resampling may have lowered
  // the score of the former best); of equal scores, the one of more runs.
  best_score_ = GenomeScore{};
  for (const auto& [g, sc] : cache_)
    if (best_score_.runs == 0 || sc.f_ep > best_score_.f_ep ||
        (sc.f_ep == best_score_.f_ep && sc.runs > best_score_.runs)) {
      best_ = g;
      best_score_ = sc;
    }
}

void Programmer::resample() {
  // Noisy fitness: a genome scored on `repeats` seeds may rank first by luck
  // (a fast planner that succeeded on both of its seeds). Each round, the
  // cluster's `resample_top` best distinct genomes that have fewer than
  // (1 + resample_rounds)·repeats runs per mission get one more block of
  // `repeats` runs, on seeds of that block, and their scores are merged; the
  // ranking is then taken again. A lucky genome falls back after a round or
  // two; a robust one keeps its place with a score of many seeds. Seeds depend
  // only on (seed, genome, block), so scores stay scheduling-independent.
  if (opt_.resample_top <= 0 || opt_.resample_rounds <= 0) return;
  // Runs of one block: every genome has its first block, so the fewest runs in the cache.
  int per_block = 0;
  for (const auto& [g, sc] : cache_) per_block = per_block == 0 ? sc.runs : std::min(per_block, sc.runs);
  if (per_block <= 0) return;
  for (int round = 0; round < opt_.resample_rounds; ++round) {
    std::vector<std::uint64_t> distinct;
    for (std::uint64_t g : cluster_)
      if (std::find(distinct.begin(), distinct.end(), g) == distinct.end()) distinct.push_back(g);
    std::stable_sort(distinct.begin(), distinct.end(),
                     [&](std::uint64_t a, std::uint64_t b) { return cache_.at(a).f_ep > cache_.at(b).f_ep; });
    if (static_cast<int>(distinct.size()) > opt_.resample_top) distinct.resize(opt_.resample_top);
    // Each genome's next block (block 0 is its first scoring); one batch.
    std::vector<std::uint64_t> genomes, seeds;
    for (std::uint64_t g : distinct) {
      const int block = cache_.at(g).runs / per_block;
      if (block > opt_.resample_rounds) continue;
      genomes.push_back(g);
      seeds.push_back(resample_seed(block));
    }
    if (genomes.empty()) return;
    std::vector<GenomeScore> got;
    eval_.evaluate(genomes, seeds, opt_.repeats, got);
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      cache_[genomes[i]] = merge_scores(cache_.at(genomes[i]), got[i], opt_);
      evaluations_ += got[i].evaluations;
    }
  }
}

void Programmer::record() {
  GenerationRecord r;
  r.generation = generation_;
  std::vector<double> f;
  for (const auto& s : scores_) f.push_back(s.f_ep);
  std::sort(f.begin(), f.end());
  r.best_f_ep = best_score_.f_ep;
  r.median_f_ep = f.empty() ? 0 : (f.size() % 2 ? f[f.size() / 2] : 0.5 * (f[f.size() / 2 - 1] + f[f.size() / 2]));
  r.best_genome = best_;
  r.best_fitness = best_score_.raw_fitness;
  r.best_success = best_score_.success;
  r.best_time_s = best_score_.time_s;
  r.evaluations = evaluations_;
  r.elapsed_s = elapsed_s();
  r.evals_per_s = r.elapsed_s > 0 ? static_cast<double>(evaluations_) / r.elapsed_s : 0;
  log_.push_back(r);
}

bool Programmer::done() const {
  if (!started_) return false;
  if (opt_.generations > 0 && generation_ >= opt_.generations) return true;
  // The clocks of several ranks differ: all ranks stop when any one's budget has run out.
  // The budget covers the re-scoring of the finalists too (finalize_estimate_s).
  return opt_.budget_s > 0 && eval_.agree(elapsed_s() + finalize_estimate_s() >= opt_.budget_s);
}

double Programmer::elapsed_s() const { return elapsed_before_ + (wall_now() - t0_); }

double Programmer::finalize_estimate_s() const { return finalize_estimate_s(elapsed_s()); }

double Programmer::finalize_estimate_s(double elapsed) const {
  // finalize() runs final_candidates genomes x final_repeats x missions (a
  // genome's first block is missions x repeats runs). The finalists are the
  // best genomes, often the slowest too (big populations, repair): each is
  // costed at its own mean run time, converted to this evolution's wall time
  // by the ratio of wall time so far to the summed run times of every run so
  // far (threads, overheads and the model's blind spots included).
  long runs = 0;
  int per_block = 0;
  double work = 0;
  for (const auto& [g, sc] : cache_) {
    runs += sc.runs;
    work += sc.runs * sc.time_s;
    per_block = per_block == 0 ? sc.runs : std::min(per_block, sc.runs);
  }
  if (runs <= 0 || per_block <= 0) return 0;
  const double missions = static_cast<double>(per_block) / std::max(1, opt_.repeats);
  const double finalist_runs = opt_.final_repeats * missions;
  const std::vector<std::uint64_t> top = top_genomes(opt_.final_candidates);
  // The race: its racers are not known before the re-scoring; the best by
  // the evolution's score stand in for them.
  const int racers = race_size(static_cast<int>(top.size()));
  const double race_runs = race_repeats_per_mission(opt_, static_cast<int>(std::lround(missions))) * missions;
  if (!(work > 0))
    return elapsed / static_cast<double>(runs) * (static_cast<double>(top.size()) * finalist_runs + racers * race_runs);
  double finalists = 0, race = 0;
  for (std::size_t i = 0; i < top.size(); ++i) {
    finalists += cache_.at(top[i]).time_s;
    if (static_cast<int>(i) < racers) race += cache_.at(top[i]).time_s;
  }
  return (finalists * finalist_runs + race * race_runs) * (elapsed / work);
}

int race_repeats_per_mission(const ProgrammerOptions& opt, int missions) {
  const int m = std::max(1, missions);
  return (opt.final_race_repeats + m - 1) / m;
}

int Programmer::race_size(int finalists) const {
  const int n = std::min(opt_.final_race, finalists);
  return n >= 2 && opt_.final_race_repeats > 0 ? n : 0;
}

void Programmer::step() {
  if (!started_) start();
  if (interrupted_ || done()) return;
  const ProgrammerSnapshot before{rng_.state(), generation_, cluster_,     scores_,     cache_,
                                  best_,        best_score_, evaluations_, log_.size(), started_};
  const int n = static_cast<int>(cluster_.size());
  // Survival of the fittest: rank by F_EP, rescale ranks to 1.2 (best) .. 0.8
  // (worst); at the later stage genomes whose runs exceed E_t are removed.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores_[a].f_ep > scores_[b].f_ep; });
  // Progress by generations; with a budget alone by wall time, agreed between
  // the ranks of a cluster so that they all take the same step.
  const double progress = opt_.generations > 0
                              ? static_cast<double>(generation_) / opt_.generations
                              : (eval_.agree(elapsed_s() / opt_.budget_s >= opt_.later_stage) ? 1.0 : 0.0);
  const std::vector<double> weight = breeding_weights(scores_, progress, opt_);
  double total = 0;
  for (double w : weight) total += w;
  auto roulette = [&]() {
    double u = rng_.uniform() * total;
    for (int i = 0; i < n; ++i) {
      u -= weight[i];
      if (u < 0 && weight[i] > 0) return i;
    }
    return order[0];
  };
  std::vector<std::uint64_t> next;
  for (int r = 0; r < n && static_cast<int>(next.size()) < opt_.elites; ++r)
    if (weight[order[r]] > 0) next.push_back(cluster_[order[r]]);
  while (static_cast<int>(next.size()) < n) {
    const std::uint64_t a = cluster_[roulette()], b = cluster_[roulette()];
    std::uint64_t child = rng_.chance(opt_.crossover_rate) ? crossover_genomes(a, b, rng_) : a;
    child = opt_.fixed.apply(mutate_genome(child, opt_.mutation_rate, rng_));
    next.push_back(child);
  }
  cluster_.swap(next);
  ++generation_;
  score_cluster();
  if (discard_if_cancelled(before)) return;
  record();
}

void Programmer::run(const std::function<void(const GenerationRecord&)>& observer) {
  if (!started_) {
    start();
    if (interrupted_) return;
    if (observer) observer(log_.back());
  }
  while (!interrupted_ && !done()) {
    step();
    if (interrupted_) return;
    if (observer) observer(log_.back());
  }
}

GenomeScore Programmer::rescore(std::uint64_t genome, int repeats) {
  std::vector<GenomeScore> out;
  // Fresh seeds: a seed base that the evolution never used.
  eval_.evaluate({genome}, rescore_seed(), repeats, out);
  return out.at(0);
}

std::vector<std::uint64_t> Programmer::top_genomes(int k) const {
  std::vector<std::pair<std::uint64_t, GenomeScore>> all(cache_.begin(), cache_.end());
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.second.f_ep > b.second.f_ep; });
  std::vector<std::uint64_t> top;
  for (const auto& [g, sc] : all) {
    if (static_cast<int>(top.size()) >= std::max(1, k)) break;
    top.push_back(g);
  }
  return top;
}

std::uint64_t Programmer::resample_seed(int block) const {
  return block == 0 ? opt_.seed : derive_seed(opt_.seed, {0x52534D50ULL, static_cast<std::uint64_t>(block)});
}

std::pair<std::uint64_t, GenomeScore> Programmer::finalize(int k, int repeats,
                                                           const std::function<void(int, int)>& progress, int chunk) {
  const std::vector<std::uint64_t> top = top_genomes(k);
  std::vector<GenomeScore> fresh;
  const double rescore_start = elapsed_s();
  const bool bounded = started_ && opt_.budget_s > 0;
  const int racers_wanted = race_size(static_cast<int>(top.size()));
  // Progress counts runs per mission (a finalist's `repeats`, a racer's race
  // runs), so that the time left it implies holds across the two stages.
  int missions = 1, done_runs = 0, total_runs = 0;
  // The finalists by their fresh F_EP, best first.
  const auto fresh_order = [&] {
    std::vector<std::size_t> order(fresh.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return fresh[a].f_ep > fresh[b].f_ep; });
    return order;
  };
  // The wall time of a race of the best `racers` re-scored so far, `per_mission`
  // runs per mission each: their run times scaled by the re-scoring's wall
  // seconds per second of run time.
  const auto race_wall_s = [&](const std::vector<std::size_t>& order, int racers, int per_mission) {
    double rescore_work = 0, race_work = 0;
    for (const GenomeScore& f : fresh) rescore_work += f.time_s * f.runs;
    for (int i = 0; i < std::min(racers, static_cast<int>(order.size())); ++i) {
      const GenomeScore& f = fresh[order[static_cast<std::size_t>(i)]];
      race_work += f.time_s * f.runs * static_cast<double>(per_mission) / std::max(1, repeats);
    }
    return rescore_work > 0 ? race_work * (elapsed_s() - rescore_start) / rescore_work : 0.0;
  };
  // In chunks (8 by default) for the progress and the budget; a genome's fresh
  // score depends only on (seed, genome), so the chunks give the scores one batch would.
  // The budget covers the re-scoring: the finalists come best first, and once
  // the next chunk would end past the budget (as long as the last one took)
  // the rest are left out; the first chunk always runs. The race comes first
  // (docs/programmer.md, "Terminate and output"): once as many finalists as
  // race are re-scored, a chunk that would leave the race less than its full
  // runs is left out too, since a shortened race picks by luck more often than
  // the finalists ranked last would have won.
  const std::size_t step =
      static_cast<std::size_t>(chunk > 0 ? chunk : std::max(1, (static_cast<int>(top.size()) + 7) / 8));
  double last_chunk_s = 0;
  for (std::size_t at = 0; at < top.size(); at += step) {
    const double now = elapsed_s();
    if (at > 0 && bounded) {
      // What the race's full runs need, once its racers are re-scored (no race: 0).
      const double race = static_cast<int>(fresh.size()) >= racers_wanted
                              ? race_wall_s(fresh_order(), racers_wanted, race_repeats_per_mission(opt_, missions))
                              : 0.0;
      if (eval_.agree(now + last_chunk_s + race > opt_.budget_s)) break;
    }
    const std::vector<std::uint64_t> part(top.begin() + static_cast<long>(at),
                                          top.begin() + static_cast<long>(std::min(top.size(), at + step)));
    std::vector<GenomeScore> got;
    eval_.evaluate(part, rescore_seed(), repeats, got);
    fresh.insert(fresh.end(), got.begin(), got.end());
    last_chunk_s = elapsed_s() - now;
    if (at == 0) {
      missions = std::max(1, got.at(0).runs / std::max(1, repeats));
      total_runs = static_cast<int>(top.size()) * repeats +
                   race_size(static_cast<int>(top.size())) * race_repeats_per_mission(opt_, missions);
    }
    done_runs += static_cast<int>(part.size()) * repeats;
    if (progress) progress(done_runs, total_runs);
  }
  // The race (docs/programmer.md, "Terminate and output"): the best of k
  // scores of 30 runs is biased upwards (a planner that succeeds on 96 % of
  // the seeds passes 30 runs in three cases of ten), so the best few get
  // final_race_repeats more fresh runs each (spread over the missions) and the best by all their fresh
  // runs wins. Their new seeds depend only on (master seed, genome), so the
  // result stays independent of threads and ranks.
  std::vector<std::size_t> order = fresh_order();
  const int racers = race_size(static_cast<int>(fresh.size()));
  if (racers > 0) {
    const int full = race_repeats_per_mission(opt_, missions);
    std::vector<std::uint64_t> genomes;
    for (int i = 0; i < racers; ++i) genomes.push_back(top[order[i]]);
    // With a budget, the race runs as many runs per racer as fit in the time
    // left (the reserve is an estimate, and the re-scoring may have taken
    // longer): all of its runs, or half, a quarter, ... down to
    // kMinRaceRepeats runs over all missions, the most that fit on every process.
    const double per_repeat = race_wall_s(order, racers, full) / full;
    const double left = opt_.budget_s - elapsed_s();
    const int fewest = (std::min(kMinRaceRepeats, opt_.final_race_repeats) + missions - 1) / missions;
    int race_repeats = full;
    while (bounded && race_repeats > 0 && eval_.agree(race_repeats * per_repeat > left))
      race_repeats = race_repeats / 2 >= fewest ? race_repeats / 2 : 0;
    if (race_repeats > 0) {
      // One racer at a time, for the progress line (a race can take minutes);
      // its runs still spread over every thread, and the seeds depend only on
      // (race seed, genome), so the scores are those of one batch.
      total_runs = done_runs + racers * race_repeats;
      for (int i = 0; i < racers; ++i) {
        std::vector<GenomeScore> got;
        eval_.evaluate({genomes[static_cast<std::size_t>(i)]}, race_seed(), race_repeats, got);
        fresh[order[i]] = merge_scores(fresh[order[i]], got.at(0), opt_);
        done_runs += race_repeats;
        if (progress) progress(done_runs, total_runs);
      }
      std::stable_sort(order.begin(), order.begin() + racers,
                       [&](std::size_t a, std::size_t b) { return fresh[a].f_ep > fresh[b].f_ep; });
    }
  }
  return {top[order[0]], fresh[order[0]]};
}

namespace {

nlohmann::json score_json(const GenomeScore& s) {
  return {{"fitness", s.fitness},     {"raw_fitness", s.raw_fitness}, {"time_s", s.time_s}, {"success", s.success},
          {"violation", s.violation}, {"evaluations", s.evaluations}, {"runs", s.runs},     {"f_ep", s.f_ep}};
}

// Typed fields of a checkpoint: a wrong type, a value out of range or a
// missing field is an InputError naming the field.
[[noreturn]] void bad_field(const std::string& field, const std::string& what) {
  throw InputError(fmt::format("{}: {}", field, what));
}

const nlohmann::json& field_of(const nlohmann::json& j, const char* key, const std::string& field) {
  if (!j.is_object()) bad_field(field, fmt::format("expected an object, got {}", j.dump().substr(0, 60)));
  auto it = j.find(key);
  if (it == j.end()) bad_field(field.empty() ? key : field + "." + key, "missing (required)");
  return *it;
}

double number_of(const nlohmann::json& v, const std::string& field) {
  if (!v.is_number()) bad_field(field, fmt::format("expected a number, got {}", v.dump().substr(0, 60)));
  return v.get<double>();
}

long integer_of(const nlohmann::json& v, const std::string& field, long lo, long hi) {
  if (!v.is_number_integer()) bad_field(field, fmt::format("expected an integer, got {}", v.dump().substr(0, 60)));
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)
                             : (v.get<long>() < lo || v.get<long>() > hi))
    bad_field(field, fmt::format("{} is outside [{}, {}]", v.dump(), lo, hi));
  return v.get<long>();
}

std::uint64_t genome_of(const nlohmann::json& v, const std::string& field) {
  if (!v.is_string()) bad_field(field, fmt::format("expected a genome string, got {}", v.dump().substr(0, 60)));
  try {
    return parse_genome(v.get<std::string>());
  } catch (const ConfigError& e) {
    bad_field(field, e.what());
  }
}

constexpr long kIntMax = std::numeric_limits<int>::max();
constexpr long kLongMax = std::numeric_limits<long>::max();

GenomeScore score_from(const nlohmann::json& j, const std::string& f) {
  GenomeScore s;
  const auto num = [&](const char* k) { return number_of(field_of(j, k, f), f + "." + k); };
  s.fitness = num("fitness"), s.raw_fitness = num("raw_fitness"), s.time_s = num("time_s");
  s.success = num("success"), s.violation = num("violation");
  s.evaluations = integer_of(field_of(j, "evaluations", f), f + ".evaluations", 0, kLongMax);
  s.runs = static_cast<int>(integer_of(field_of(j, "runs", f), f + ".runs", 0, kIntMax));
  s.f_ep = num("f_ep");
  return s;
}

}  // namespace

std::string Programmer::save_state() const {
  nlohmann::json j;
  j["format"] = 1;
  j["kind"] = "evoprog-checkpoint";
  j["seed"] = opt_.seed;
  j["cluster_size"] = opt_.cluster;
  j["repeats"] = opt_.repeats;
  j["resample"] = {opt_.resample_top, opt_.resample_rounds};
  j["onboard"] = genome_to_hex(opt_.onboard);
  if (!opt_.fixed.empty()) j["fixed"] = {genome_to_hex(opt_.fixed.mask), genome_to_hex(opt_.fixed.bits)};
  j["generation"] = generation_;
  j["rng"] = rng_.state();
  nlohmann::json cl = nlohmann::json::array();
  for (auto g : cluster_) cl.push_back(genome_to_hex(g));
  j["cluster"] = cl;
  nlohmann::json cache = nlohmann::json::object();
  for (const auto& [g, s] : cache_) cache[genome_to_hex(g)] = score_json(s);
  j["cache"] = cache;
  j["best"] = genome_to_hex(best_);
  j["best_score"] = score_json(best_score_);
  j["evaluations"] = evaluations_;
  j["elapsed_s"] = elapsed_s();
  nlohmann::json lg = nlohmann::json::array();
  for (const auto& r : log_)
    lg.push_back({r.generation, r.best_f_ep, r.median_f_ep, genome_to_hex(r.best_genome), r.best_fitness,
                  r.best_success, r.best_time_s, r.evaluations, r.elapsed_s, r.evals_per_s});
  j["log"] = lg;
  return j.dump();
}

void Programmer::load_state(const std::string& text) {
  // Everything is read into locals first: a refused checkpoint leaves the Programmer as it was.
  const nlohmann::json j = parse_json_text(text, "checkpoint");
  if (!j.is_object()) bad_field("(top)", "expected a JSON object");
  if (auto k = j.find("kind"); k == j.end() || *k != "evoprog-checkpoint")
    throw InputError("kind: not an evoprog checkpoint (evoprog-checkpoint)");
  const auto get = [&](const char* key) -> const nlohmann::json& { return field_of(j, key, ""); };
  const nlohmann::json& seed = get("seed");
  const nlohmann::json& resample = get("resample");
  if (!seed.is_number_unsigned() || seed.get<std::uint64_t>() != opt_.seed ||
      integer_of(get("cluster_size"), "cluster_size", 0, kIntMax) != opt_.cluster ||
      integer_of(get("repeats"), "repeats", 0, kIntMax) != opt_.repeats ||
      genome_of(get("onboard"), "onboard") != opt_.onboard ||
      resample != nlohmann::json{opt_.resample_top, opt_.resample_rounds} ||
      j.value("fixed", nlohmann::json()) !=
          (opt_.fixed.empty() ? nlohmann::json()
                              : nlohmann::json{genome_to_hex(opt_.fixed.mask), genome_to_hex(opt_.fixed.bits)}))
    throw ConfigError(
        "the checkpoint was written by an evolution with other settings (seed, cluster, repeats, resampling, "
        "on-board genome or fixed fields); resume with the same settings");
  const int generation = static_cast<int>(integer_of(get("generation"), "generation", 0, kIntMax));
  const nlohmann::json& rng = get("rng");
  if (!rng.is_array() || rng.size() != 6) bad_field("rng", "expected 6 unsigned integers");
  std::array<std::uint64_t, 6> rng_state{};
  for (std::size_t i = 0; i < 6; ++i) {
    if (!rng[i].is_number_unsigned()) bad_field(fmt::format("rng[{}]", i), "expected an unsigned integer");
    rng_state[i] = rng[i].get<std::uint64_t>();
  }
  const nlohmann::json& cl = get("cluster");
  if (!cl.is_array() || cl.size() != static_cast<std::size_t>(opt_.cluster))
    bad_field("cluster", fmt::format("expected a list of {} genomes", opt_.cluster));
  std::vector<std::uint64_t> cluster;
  for (std::size_t i = 0; i < cl.size(); ++i) cluster.push_back(genome_of(cl[i], fmt::format("cluster[{}]", i)));
  const nlohmann::json& ca = get("cache");
  if (!ca.is_object()) bad_field("cache", "expected an object of genome: score");
  std::map<std::uint64_t, GenomeScore> cache;
  for (const auto& [k, v] : ca.items()) cache[genome_of(nlohmann::json(k), "cache." + k)] = score_from(v, "cache." + k);
  std::vector<GenomeScore> scores;
  for (std::size_t i = 0; i < cluster.size(); ++i) {
    auto it = cache.find(cluster[i]);
    if (it == cache.end()) bad_field(fmt::format("cluster[{}]", i), "this genome has no score in the cache");
    scores.push_back(it->second);
  }
  const std::uint64_t best = genome_of(get("best"), "best");
  const GenomeScore best_score = score_from(get("best_score"), "best_score");
  const long evaluations = integer_of(get("evaluations"), "evaluations", 0, kLongMax);
  const double elapsed = number_of(get("elapsed_s"), "elapsed_s");
  if (!(elapsed >= 0)) bad_field("elapsed_s", "must not be negative");
  const nlohmann::json& lg = get("log");
  if (!lg.is_array()) bad_field("log", "expected a list of generation records");
  std::vector<GenerationRecord> log;
  for (std::size_t i = 0; i < lg.size(); ++i) {
    const nlohmann::json& r = lg[i];
    const std::string f = fmt::format("log[{}]", i);
    if (!r.is_array() || r.size() != 10) bad_field(f, "expected a record of 10 values");
    const auto num = [&](std::size_t k) { return number_of(r[k], fmt::format("{}[{}]", f, k)); };
    GenerationRecord g;
    g.generation = static_cast<int>(integer_of(r[0], f + "[0]", 0, kIntMax));
    g.best_f_ep = num(1), g.median_f_ep = num(2), g.best_genome = genome_of(r[3], f + "[3]");
    g.best_fitness = num(4), g.best_success = num(5), g.best_time_s = num(6);
    g.evaluations = integer_of(r[7], f + "[7]", 0, kLongMax);
    g.elapsed_s = num(8), g.evals_per_s = num(9);
    log.push_back(g);
  }
  generation_ = generation;
  rng_.set_state(rng_state);
  cluster_ = std::move(cluster);
  cache_ = std::move(cache);
  scores_ = std::move(scores);
  best_ = best;
  best_score_ = best_score;
  evaluations_ = evaluations;
  elapsed_before_ = elapsed;
  log_ = std::move(log);
  started_ = true;
  t0_ = wall_now();
}

}  // namespace evoprog
