#pragma once
// The Evolutionary Programmer (paper section IV, Fig. "The Evolutionary
// Programmer software architecture"): a GA over 64-bit planner genomes. Each
// genome is decoded, run on the scenario's missions and scored by
// F_EP = 1 / (W1·F + W2·F_t/E_t) (eq. `F_EP`). See docs/programmer.md.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/planner/genome.hpp"

namespace evoprog {

/// How a genome's planning time F_t is taken.
enum class TimeMode {
  Measured,  ///< CPU time of the run, as the paper
  Model,     ///< model time from the work done: the same on every machine (default)
};

/// The user's settings of one evolution.
struct ProgrammerOptions {
  int cluster = 20;                 ///< genomes in the software cluster
  int generations = 30;             ///< outer generations (0 = until the budget)
  double budget_s = 0;              ///< wall-time limit (0 = none); checked between generations
  double expected_time_s = 0.01;    ///< E_t, the expected running time of a planner
  double w1 = 0.9, w2 = 0.1;        ///< W1, W2 of eq. `F_EP` (W1 + W2 = 1)
  int repeats = 2;                  ///< planning runs (seeds) per genome and mission
  int final_repeats = 30;           ///< fresh seeds per mission for re-scoring the best genomes
  int final_candidates = 16;        ///< how many of the best genomes are re-scored on fresh seeds
  int final_race = 4;               ///< the best re-scored finalists that race on more fresh seeds (< 2 = no race)
  int final_race_repeats = 100;     ///< runs of each racer, spread over the missions, at least one per mission
  int resample_top = 4;             ///< each generation, the cluster's best genomes get more runs (0 = never)
  int resample_rounds = 4;          ///< at most this many extra blocks of `repeats` runs per genome
  double crossover_rate = 0.9;      ///< per pair, uniform crossover over the genome's fields
  double mutation_rate = 1.0 / 64;  ///< per bit
  int elites = 1;                   ///< best genomes copied unchanged
  double later_stage = 0.5;         ///< from this share of the generations on, genomes with F_t > E_t are removed
  TimeMode time = TimeMode::Model;
  std::uint64_t seed = 1;
  std::uint64_t onboard = 0;  ///< the on-board planner's genome, first member of the cluster
  /// Genome fields held fixed in every genome of the evolution, the on-board one
  /// included (`--fix FIELD=N`; the bench suites' uniform budget, docs/bench.md).
  FixedFields fixed{};
  /// A bound on one planner run: 100 000 evaluations and 5·E_t of its clock (set by the Programmer).
  StopCondition planner_limit{.max_evaluations = 100000, .max_seconds = 0};
  /// The rates of model time: the reference constants, or this machine's
  /// calibration (evolve --calibrate, planner/calibration.hpp), written into planner.json.
  ModelRates model_rates{};
};

/// The score of one genome over its runs.
struct GenomeScore {
  double fitness = 0;      ///< F: the mean quality of the returned paths (F plus penalties, docs/programmer.md)
  double raw_fitness = 0;  ///< mean F of eq. `muti-object` alone
  double time_s = 0;       ///< F_t: mean time of one run (seconds, per TimeMode)
  double success = 0;      ///< share of successful runs
  double violation = 0;    ///< mean total constraint violation
  long evaluations = 0;    ///< total evaluations of all runs
  int runs = 0;
  double f_ep = 0;  ///< eq. `F_EP`
};

/// One planning job: genome g, mission index and repetition; its seed is a pure
/// function of (master seed, genome, mission, repetition), so scores do not
/// depend on scheduling, threads or processes.
std::uint64_t job_seed(std::uint64_t master, std::uint64_t genome, int mission, int repetition);

/// Scores a batch of genomes; every implementation gives the same scores for
/// the same inputs in Model time (serial, threads, MPI).
class GenomeEvaluator {
 public:
  virtual ~GenomeEvaluator() = default;
  /// Writes out[i] for genomes[i]: each genome runs `repeats` times on every
  /// mission with seeds job_seed(seed_bases[i], genomes[i], mission, r). One
  /// batch: the evaluator may run all of its runs at once.
  virtual void evaluate(const std::vector<std::uint64_t>& genomes, const std::vector<std::uint64_t>& seed_bases,
                        int repeats, std::vector<GenomeScore>& out) = 0;
  /// The same with one seed base for every genome.
  void evaluate(const std::vector<std::uint64_t>& genomes, std::uint64_t seed_base, int repeats,
                std::vector<GenomeScore>& out) {
    evaluate(genomes, std::vector<std::uint64_t>(genomes.size(), seed_base), repeats, out);
  }
  virtual std::string name() const = 0;
  /// The rates of model time its planner runs take from now on (evolve's
  /// second calibration, api/evolve.hpp); the options' model_rates until then.
  virtual void set_model_rates(const ModelRates& rates) = 0;
  /// A decision all processes must share (the wall-time budget): the cluster
  /// evaluator makes it true on every rank when it is true on any; one process
  /// keeps its own flag. Called by every rank at the same point.
  virtual bool agree(bool local_flag) { return local_flag; }
  /// A flag that, once true, makes evaluate() stop launching planner runs
  /// (issue 13: an interrupted evolution); the batch is then incomplete and
  /// its scores must be discarded. nullptr: never cancelled.
  virtual void set_cancel(const std::atomic<bool>* flag) { cancel_ = flag; }
  /// True once the cancel flag is set.
  bool cancel_requested() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }

 protected:
  const std::atomic<bool>* cancel_ = nullptr;
};

/// One planning run of a genome: the returned path's evaluation, its time
/// (per TimeMode) and its evaluations.
struct RunOutcome {
  Evaluation eval;
  double time_s = 0;
  long evaluations = 0;
};

/// One run of `genome` on mission `mission_index` with repetition `repetition`
/// (seed job_seed(seed_base, genome, mission_index, repetition)).
RunOutcome run_genome(std::uint64_t genome, const std::shared_ptr<const CostModel>& mission, int mission_index,
                      std::uint64_t seed_base, int repetition, const ProgrammerOptions& opt);
/// A genome's score from its runs, in mission-major, repetition-minor order.
GenomeScore aggregate_runs(const std::vector<RunOutcome>& runs, const ProgrammerOptions& opt);
/// A rough relative cost of one run of `genome` (population x control points),
/// for scheduling the largest jobs first.
double estimated_cost(std::uint64_t genome);

/// Runs one genome on all missions: run_genome for each mission and repetition,
/// then aggregate_runs.
GenomeScore score_genome(std::uint64_t genome, const std::vector<std::shared_ptr<const CostModel>>& missions,
                         std::uint64_t seed_base, int repeats, const ProgrammerOptions& opt);

/// The bound every planner run gets during the evolution (and keeps when the
/// evolved planner is deployed): opt.planner_limit, with 5·E_t of the run's
/// clock when no time is set.
StopCondition run_limit(const ProgrammerOptions& opt);
/// The clock of planner runs: the model clock in Model time, else the wall clock.
ClockKind run_clock(const ProgrammerOptions& opt);

/// The score of a genome over the runs of both `a` and `b` (run-weighted means,
/// summed evaluations, F_EP recomputed): how resampled runs join a score.
GenomeScore merge_scores(const GenomeScore& a, const GenomeScore& b, const ProgrammerOptions& opt);

/// A racer's runs per mission in Programmer::finalize: opt.final_race_repeats
/// spread over the missions, at least one on each.
int race_repeats_per_mission(const ProgrammerOptions& opt, int missions);

/// Eq. `F_EP`: 1 / (W1·F + W2·F_t/E_t).
double f_ep(double fitness, double time_s, const ProgrammerOptions& opt);

/// The rank rescaling of section IV.B: the best of n genomes scores 1.2, the
/// worst 0.8, the others linearly in between by rank (rank 0 = best).
double rank_score(int rank, int n);

/// Roulette weights of a cluster: the rescaled rank score of each genome, or 0
/// for a genome whose runs exceed E_t once progress has reached the later stage.
std::vector<double> breeding_weights(const std::vector<GenomeScore>& scores, double progress,
                                     const ProgrammerOptions& opt);

/// Bit-level operators on genomes (section IV.B): uniform crossover and bit flips.
std::uint64_t crossover_genomes(std::uint64_t a, std::uint64_t b, Rng& rng);
std::uint64_t mutate_genome(std::uint64_t g, double rate, Rng& rng);

/// Evaluators: one thread, or a pool of threads (oneTBB).
std::unique_ptr<GenomeEvaluator> make_serial_evaluator(std::vector<std::shared_ptr<const CostModel>> missions,
                                                       ProgrammerOptions opt);
std::unique_ptr<GenomeEvaluator> make_thread_evaluator(std::vector<std::shared_ptr<const CostModel>> missions,
                                                       ProgrammerOptions opt, int threads);

/// One row of the convergence log.
struct GenerationRecord {
  int generation = 0;
  double best_f_ep = 0, median_f_ep = 0;
  std::uint64_t best_genome = 0;
  double best_fitness = 0, best_success = 0, best_time_s = 0;
  long evaluations = 0;  ///< planner evaluations so far
  double elapsed_s = 0;  ///< wall time so far
  double evals_per_s = 0;
};

struct ProgrammerSnapshot;

/// The outer GA. step() is one generation; run() steps until done.
class Programmer {
 public:
  Programmer(ProgrammerOptions opt, GenomeEvaluator& evaluator);

  /// Builds and scores the initial cluster (the on-board genome plus random ones).
  void start();
  void step();
  bool done() const;
  /// Runs until done or interrupted; `observer` sees each generation's record.
  void run(const std::function<void(const GenerationRecord&)>& observer = {});
  /// Makes the evolution interruptible (issue 13): once `flag` is true the
  /// evaluator stops launching runs, the generation under way is discarded
  /// (the state is that of the last complete generation) and run() returns.
  /// Every rank of a cluster must set a flag; the ranks agree on the decision.
  void set_cancel(const std::atomic<bool>* flag);
  /// True when a generation was discarded because the cancel flag was set.
  bool interrupted() const { return interrupted_; }
  /// True once the initial cluster is scored (there is a state to save).
  bool started() const { return started_; }

  const ProgrammerOptions& options() const { return opt_; }
  /// Runs from now on take these rates of model time (options().model_rates
  /// and the evaluator's): evolve's second calibration, before the re-scoring.
  void set_model_rates(const ModelRates& rates);
  int generation() const { return generation_; }
  const std::vector<std::uint64_t>& cluster() const { return cluster_; }
  const std::vector<GenomeScore>& scores() const { return scores_; }
  const std::vector<GenerationRecord>& log() const { return log_; }
  /// The best genome so far (highest F_EP) and its score.
  std::uint64_t best() const { return best_; }
  const GenomeScore& best_score() const { return best_score_; }
  /// Re-scores a genome on fresh seeds (never used during the evolution).
  GenomeScore rescore(std::uint64_t genome, int repeats);
  /// The reported planner, robust against luck: the `k` best distinct genomes
  /// ever scored are re-scored on `repeats` fresh seeds; then the
  /// ProgrammerOptions::final_race best of them by the re-scored F_EP get
  /// final_race_repeats more runs (spread over the missions, at least one per mission) on a second fresh seed base
  /// (race_seed()), and the best racer by its F_EP over all its fresh runs
  /// wins. Returns it with its fresh score (both stages merged).
  /// `progress(done, total)` is called after each chunk of `chunk` genomes (0 = an eighth of them)
  /// and after each racer; it counts runs per mission (a finalist counts `repeats`, a racer its
  /// race runs), so that `total` is proportional to the work of both stages.
  /// With a budget (ProgrammerOptions::budget_s), a chunk that would end past it
  /// (judged by the last chunk's time) is not started: the best of the finalists
  /// re-scored so far wins (the first chunk always runs). Once as many finalists
  /// as race are re-scored, a chunk after which the race's full runs would not
  /// fit is not started either; the race runs as many of its runs per racer as
  /// fit in the time left (halving, none below 10).
  std::pair<std::uint64_t, GenomeScore> finalize(int k, int repeats, const std::function<void(int, int)>& progress = {},
                                                 int chunk = 0);
  /// The `k` best distinct genomes ever scored, by their evolution F_EP.
  std::vector<std::uint64_t> top_genomes(int k) const;
  /// The evolution's score of a genome scored before (throws if it was not).
  const GenomeScore& score_of(std::uint64_t genome) const { return cache_.at(genome); }
  /// The seed base of the re-scoring on fresh seeds (never used by the evolution).
  std::uint64_t rescore_seed() const { return derive_seed(opt_.seed, {0x46524553ULL}); }
  /// The seed base of the finalists' race (fresh too, disjoint from rescore_seed()).
  std::uint64_t race_seed() const { return derive_seed(opt_.seed, {0x46524553ULL, 0x52414345ULL}); }
  /// The seed base of a genome's block of runs: block 0 is its first scoring
  /// (the master seed), blocks 1.. are the resampling rounds.
  std::uint64_t resample_seed(int block) const;
  long evaluations() const { return evaluations_; }
  /// The wall time finalize(final_candidates, final_repeats) is expected to take,
  /// the race included: each finalist's mean run time, scaled by the ratio of
  /// the wall time so far to the summed run times so far; the budget keeps it in reserve.
  double finalize_estimate_s() const;
  /// The same after `elapsed_s` of wall time.
  double finalize_estimate_s(double elapsed_s) const;

  /// The whole state as JSON text, and back (checkpoints).
  std::string save_state() const;
  void load_state(const std::string& json_text);

 private:
  /// Wall seconds of this evolution so far, those before a resume included.
  double elapsed_s() const;
  /// How many finalists race: final_race, at most `finalists`; 0 when fewer than two would.
  int race_size(int finalists) const;
  void score_cluster();
  void resample();
  void record();
  /// After a batch: true (and the state of `before` restored) when the cancel flag was set.
  bool discard_if_cancelled(const ProgrammerSnapshot& before);
  ProgrammerOptions opt_;
  GenomeEvaluator& eval_;
  Rng rng_;
  int generation_ = 0;
  bool started_ = false;
  std::vector<std::uint64_t> cluster_;
  std::vector<GenomeScore> scores_;
  std::vector<GenerationRecord> log_;
  std::map<std::uint64_t, GenomeScore> cache_;  // every genome scored so far
  std::uint64_t best_ = 0;
  GenomeScore best_score_;
  long evaluations_ = 0;
  double elapsed_before_ = 0;  // wall time of earlier sessions (resume)
  double t0_ = 0;
  const std::atomic<bool>* cancel_ = nullptr;
  bool interrupted_ = false;
};

}  // namespace evoprog
