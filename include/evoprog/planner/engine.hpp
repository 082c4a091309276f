#pragma once
// The planner pipeline: a PlannerSpec's operators run as one evolutionary loop
// (paper section III, Fig. "Overview of Evolutionary algorithm for path
// planning"). Planner::run is a loop of Planner::step.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evoprog/operators/select.hpp"
#include "evoprog/operators/variation.hpp"
#include "evoprog/planner/stop.hpp"
#include "evoprog/search/deadline.hpp"
#include "evoprog/search/spec.hpp"

namespace evoprog {

/// A replacement for the spec's own ending criterion (End, End_param): how the
/// equal-budget comparisons give every planner the same generations or the
/// same running time (docs/bench.md).
struct EndingOverride {
  EndKind kind = EndKind::Generations;
  int generations = 100;  ///< with kind = Generations
  double seconds = 0.01;  ///< with kind = Time, under the run's clock
};

/// How a planner run measures its time (its `End = running time` limit and
/// the time it reports): the wall clock, or a model of its work that is the
/// same on every machine and under any load (docs/programmer.md).
enum class ClockKind { Wall, Model };

/// Model time (docs/programmer.md "Time"): what a run's work costs on the
/// reference machine. An evaluation costs its Problem's reference_evaluation_s
/// (decoding, smoother, cost model) plus the reference time of the
/// path-dependent work it reports (Evaluation::work, e.g. the threats a path
/// flies through: Problem::reference_work_s); the rest of the work is counted in
/// ModelWork and costs, per unit (fitted to the wall time of random genomes on
/// Cases 1-4 and the paper's maps, docs/speed.md): an individual in a
/// generation (operators, sort, replacement: reference_individual_s, which
/// depends on the planner's operators and its genes), a gene drawn by
/// heuristic_individual, an antibody distance between two individuals and
/// each gene it reads, a forbid-clones comparison of two individuals.
/// A heuristic gene: 15 ns since keep_freed_memory() works (21 ns before,
/// fitted to runs that faulted their pages in again; docs/speed.md
/// "keep_freed_memory() did nothing").
inline constexpr double kModelSecondsPerHeuristicGene = 15e-9;
/// The antibody's distances stop once they are decided (genes_near): a
/// rate per distance and per gene read, fitted by
/// build/bin/evoprog_operator_rates with scripts/fit-operator-rates.py
/// (docs/speed.md "The antibody's distances stop early").
inline constexpr double kModelSecondsPerAntibodyPair = 20e-9;
inline constexpr double kModelSecondsPerPairGene = 1.26e-9;
inline constexpr double kModelSecondsPerClonePair = 1.9e-9;
/// Rpar's own work besides its evaluations (RepairWork): per gene of the
/// control points scanned for violations and of the trials copied and put
/// back into the representation, and per control point moved or redrawn
/// (terrain, zones). Measured by build/bin/evoprog_operator_rates with
/// scripts/fit-operator-rates.py (docs/speed.md "The repair's own work").
inline constexpr double kModelSecondsPerRepairGene = 0.88e-9;
inline constexpr double kModelSecondsPerRepairMove = 33e-9;

/// Reference time of one individual in one generation of a planner with
/// `genes` genes: the work of its Exploit, Explore, So and Se operators (a
/// table measured slot by slot, src/planner/model_rates.cpp) and of the rest
/// of a generation (fitted scale). docs/speed.md "The operators' work, slot by slot".
double reference_individual_s(const PlannerSpec& spec, int genes);
/// Reference time of one individual in a rank by the planner's sort beyond
/// the generation's own (which reference_individual_s counts): those before
/// injection and PFIH, migration's and Case2 adjust's. The sort's part of the
/// same table and the penalty sort's own rank, measured by BM_Rank
/// (docs/speed.md "The sorts' ranks").
double reference_rank_s(const PlannerSpec& spec, int genes);

/// The work of a run that model time counts beyond its evaluations.
struct ModelWork {
  double individual_s = 0;     ///< the planner's reference_individual_s
  double individuals = 0;      ///< population size, per population and generation
  double rank_s = 0;           ///< the planner's reference_rank_s
  double ranked = 0;           ///< individuals ranked beyond each generation's own rank
  double heuristic_genes = 0;  ///< genes of heuristic individuals (initial population, restarts, injection)
  double antibody_pairs = 0;   ///< antibody: pairwise distances taken
  double pair_genes = 0;       ///< antibody: genes those distances read (genes_near stops early)
  double clone_pairs = 0;      ///< forbid clones: pairs compared
  RepairWork repair;           ///< Rpar: genes scanned and copied, points moved
  /// Reference seconds of this work.
  double reference_s() const {
    return individuals * individual_s + ranked * rank_s + heuristic_genes * kModelSecondsPerHeuristicGene +
           antibody_s() + clone_pairs * kModelSecondsPerClonePair + repair_s();
  }
  double antibody_s() const {
    return antibody_pairs * kModelSecondsPerAntibodyPair + pair_genes * kModelSecondsPerPairGene;
  }
  double repair_s() const {
    return repair.genes * kModelSecondsPerRepairGene + repair.moves * kModelSecondsPerRepairMove;
  }
};

/// How this machine's speed relates to the reference machine's: model time =
/// evaluations × reference_evaluation_s × evaluation_scale + ModelWork's
/// reference_s × operator_scale, with the evaluations' fixed part
/// (reference_call_s) at call_scale instead when that differs. 1 and 1 is the reference; calibrate()
/// (planner/calibration.hpp) measures both on a machine.
struct ModelRates {
  double evaluation_scale = 1;
  double operator_scale = 1;
  /// The fixed part of each evaluation (Problem::reference_call_s), which
  /// costs other proportions than its size-dependent rest on some CPUs
  /// (docs/speed.md "The calibration fitted to planner runs"); 0 = the same
  /// as evaluation_scale, and then model time is evaluation_scale · E +
  /// operator_scale · O to the bit, as before the field existed.
  double call_scale = 0;
  double call() const { return call_scale > 0 ? call_scale : evaluation_scale; }
  /// Model time of work priced at the reference rates: evaluations (their
  /// fixed part `calls` within them) and operators.
  double model_s(double evaluations, double calls, double operators) const {
    const double o = operators * operator_scale;
    if (call() == evaluation_scale) return evaluations * evaluation_scale + o;
    return (evaluations - calls) * evaluation_scale + calls * call() + o;
  }
  /// Equal when they give every run the same model time (call_scale 0 is evaluation_scale).
  friend bool operator==(const ModelRates& a, const ModelRates& b) {
    return a.evaluation_scale == b.evaluation_scale && a.operator_scale == b.operator_scale && a.call() == b.call();
  }
};

/// What an observer sees after each generation.
struct GenerationReport {
  int generation;
  long evaluations;
  double elapsed_s;
  const Individual& best;
};
using Observer = std::function<void(const GenerationReport&)>;

/// What a report may show about one population of a run.
struct PopulationStatus {
  bool stopped = false;      ///< no longer evolves: premature (Case1, Case3 = 0) or killed (Case2 = kill)
  bool killed = false;       ///< stopped by Case2 = kill (never restarted)
  int stop_generation = -1;  ///< generation at which it stopped (-1: running)
  int restarts = 0;          ///< Case3 = 1 restarts after a Case1 prematurity
  int similar_actions = 0;   ///< Case2 reset / adjust actions taken on it
};

/// One planner run on one problem.
class Planner {
 public:
  /// Builds the operators of `spec` and the initial population(s) (evaluated).
  /// `ending` replaces the spec's ending criterion when given; `deadline` is a
  /// hard wall-clock deadline (PlanBudget::deadline_s) that holds even inside a
  /// generation and during the initial evaluations.
  Planner(const PlannerSpec& spec, std::shared_ptr<const CostModel> cost, std::uint64_t seed,
          ClockKind clock = ClockKind::Wall, const std::optional<EndingOverride>& ending = std::nullopt,
          const Deadline& deadline = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// One generation of every population.
  void step();
  /// True when the spec's ending criterion (or a stop passed to run) is met.
  bool done() const { return status_ != PlanStatus::Running; }
  /// Why the run ended (Running while running): Generations, Time and
  /// Evaluations for the ending criterion (the spec's or the override) or a
  /// StopCondition; Premature when every population stopped early, see
  /// population_status(); Deadline when the hard deadline passed (the
  /// generation in progress was cut short); Cancelled when run's `cancel` said so.
  PlanStatus status() const { return status_; }
  /// Steps until done, until `extra` or `rule` holds (both checked before
  /// the first generation and after each), or until `cancel` (polled after
  /// each generation) returns true. `rule` ends the run with the status it names.
  void run(const StopCondition& extra = {}, const Observer& observer = {}, const std::function<bool()>& cancel = {},
           const StopRule& rule = {});
  /// What a StopRule sees now.
  RunProgress progress() const;

  const PlannerSpec& spec() const { return spec_; }
  const Problem& problem() const { return *problem_; }
  std::uint64_t seed() const { return seed_; }
  int generation() const { return state_.generation; }
  long evaluations() const { return state_.evaluations; }
  double elapsed_s() const;
  /// The run's time under its clock: wall time, or model time from the work done.
  double clock_s() const;
  /// Model time of the work done so far (evaluations and operator work).
  double model_time_s() const;
  /// The evaluations' part of model time at the reference rates (before
  /// ModelRates::evaluation_scale): their reference_evaluation_s and their path work.
  double evaluation_model_s() const;
  /// The evaluations' fixed part of it: evaluations × Problem::reference_call_s.
  double call_model_s() const;
  /// The evaluations' path-dependent work so far (Evaluation::work summed).
  const PathWork& path_work() const { return ws_.work; }
  /// The operator work counted so far (model time beyond the evaluations).
  const ModelWork& model_work() const { return work_; }
  /// The rates of model time (the reference constants unless set); set before run().
  void set_model_rates(const ModelRates& rates) { rates_ = rates; }
  const ModelRates& model_rates() const { return rates_; }
  /// The best path found so far (better_path order).
  const Individual& best() const { return best_; }
  /// The best path's control points and waypoints in world coordinates.
  void best_path(Path3& control, Path3& waypoints) const;
  const std::vector<Population>& populations() const { return pops_; }
  /// One entry per population, same order as populations().
  const std::vector<PopulationStatus>& population_status() const { return pop_status_; }

 private:
  struct Slots;  // the state of the "other operators" (engine.cpp)
  void evaluate(Individual& ind);
  /// Counts `individuals` heuristic individuals drawn (model time, ModelWork).
  void count_heuristic(double individuals) { work_.heuristic_genes += individuals * problem_->layout().genes(); }
  void evolve(Population& pop, int index);
  /// A rank beyond the generation's own (before injection and PFIH, Case2
  /// adjust), counted in ModelWork::ranked.
  void rank_again(std::span<const Individual> pop, const RunState& st, Ranking& r);
  void between_populations();
  void ending_cases();
  void update_best(std::span<const Individual> pop);
  void check_end(const StopCondition& extra);

  PlannerSpec spec_;
  std::uint64_t seed_;
  std::unique_ptr<Problem> problem_;
  Rng rng_;
  RunState state_;
  Problem::Workspace ws_;
  std::unique_ptr<Sorter> sorter_;
  std::unique_ptr<Selector> selector_;
  std::vector<std::unique_ptr<Exploiter>> exploiters_;  ///< one per population
  std::unique_ptr<Explorer> explorer_;
  std::vector<double> scores_by_rank_;
  std::vector<Population> pops_;
  Individual best_;
  bool have_best_ = false;
  PlanStatus status_ = PlanStatus::Running;
  EndKind end_kind_ = EndKind::Generations;  // the spec's End, or the override's
  std::chrono::steady_clock::time_point t0_;
  double time_limit_s_ = 0;
  double mean_generation_s_ = 0;  ///< the mean clock time of a generation of run() (StopCondition::max_seconds)
  ClockKind clock_ = ClockKind::Wall;
  Deadline deadline_;
  ModelRates rates_;
  ModelWork work_;  // the operators' work, for model time
  // Scratch reused every generation.
  Ranking ranking_;
  std::vector<double> scores_;
  std::vector<int> parents_;
  std::vector<Child> children_;
  Population next_;
  Individual trial_;
  std::vector<std::vector<double>> before_;  // children before exploration (Decy)
  std::vector<char> changed_;
  std::vector<PopulationStatus> pop_status_;
  std::unique_ptr<Slots> slots_;
};

}  // namespace evoprog
