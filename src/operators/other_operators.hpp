#pragma once
// The genome's "Ending criterion" and "other operators" (paper section III.E;
// section IV.A, Tables "Ending Criterion" and "other operators"; genome.md rows
// Di, Case1 .. PFIH). Free functions and small classes used by the planner
// engine; docs/operators-other.md gives each one's source, values and design.
#include <span>
#include <vector>

#include "evoprog/operators/sort.hpp"
#include "evoprog/search/deadline.hpp"
#include "evoprog/search/population.hpp"

namespace evoprog::detail {

/// Evaluates an individual through the problem and counts the evaluation in
/// the run's counter (every evaluation an operator makes is counted). Once
/// the run's hard deadline (if any) has passed, the evaluation is skipped and
/// the individual marked worst (mark_skipped), so the best so far stays the answer.
struct Evaluator {
  const Problem& problem;
  Problem::Workspace& workspace;
  long& count;
  Deadline* deadline = nullptr;
  void operator()(Individual& ind) const {
    if (deadline && deadline->poll()) {
      mark_skipped(ind.eval);
      return;
    }
    problem.evaluate(ind.genes, workspace, ind.eval);
    ++count;
  }
};

/// Keep-if-better test of the run's sort (Sorter::better at the current state).
struct Better {
  const Sorter& sorter;
  const RunState& state;
  bool operator()(const Evaluation& a, const Evaluation& b) const { return sorter.better(a, b, state); }
};

// ---- distances (gene_distance.cpp) ----------------------------------------

/// Normalised gene distance: mean over genes of |a_k - b_k| / (hi_k - lo_k), in [0, 1].
double gene_distance(const Layout& L, std::span<const double> a, std::span<const double> b);
/// Distances taken by genes_near and the genes they read (model time counts
/// the antibody's: ModelWork::antibody_pairs, pair_genes).
struct PairWork {
  long pairs = 0, genes = 0;
};
/// gene_distance(L, a, b) < threshold, bit for bit, without the rest of the
/// sum once its partial sum decides it: the terms are >= 0, so the sum (and
/// its quotient by the number of genes) can only grow. Counts the distance
/// and the genes it read into `work`.
bool genes_near(const Layout& L, std::span<const double> a, std::span<const double> b, double threshold,
                PairWork& work);
/// Similarity 1 - gene_distance (Case2).
inline double gene_similarity(const Layout& L, std::span<const double> a, std::span<const double> b) {
  return 1.0 - gene_distance(L, a, b);
}
/// Two genomes closer than this (normalised) distance count as "the same
/// genotype" for homogenisation and antibodies (1 % of the gene box).
inline constexpr double kNearDistance = 0.01;
/// Index of the best individual of a population under better_path.
int best_index(const Population& pop);

// ---- Case1 / Case3: prematurity (prematurity.cpp) -------------------------

/// What the prematurity tests remember about one population between generations.
struct PrematurityState {
  Evaluation record;  ///< the population's best so far (better_path)
  bool have_record = false;
  int stagnant = 0;  ///< generations without improvement of `record`
  bool have_goal_ref = false;
  double goal_ref = 0;  ///< fitness of the population's first success since its (re)start
  void reset() { *this = PrematurityState{}; }
};
/// Stagnation k: 3, 5, 10, 20 generations; homogenisation share 0.5, 0.6, 0.8,
/// 0.9; goal factor 1.3, 1.2, 1.15, 1.1.
int stagnation_generations(int param);
double homogenisation_share(int param);
double goal_factor(int param);
/// Updates `st` with the population's state after a generation and returns
/// true when the population is premature under Case1 = `kind`.
bool premature(PrematureKind kind, int param, const Population& pop, int best, const Layout& L, PrematurityState& st);

// ---- Case2, Case3, Di: whole-population actions (multipop.cpp) -----------

/// Case2 similarity thresholds 0.80, 0.85, 0.90, 0.95.
double similarity_threshold(int param);
/// Re-initialises `pop` with heuristic individuals (evaluated); when `keep` >= 0
/// that individual survives (moved to slot 0).
void reinitialise(Population& pop, int keep, const Problem& problem, Rng& rng, const Evaluator& eval);
/// Case2 "adjust": the worse half of `pop` (under `r`) is re-initialised.
void adjust_population(Population& pop, const Ranking& r, const Problem& problem, Rng& rng, const Evaluator& eval);
/// Migrants per population: 0 when rate = 0, else max(1, round(rate * size)) (at most size - 1).
int migrant_count(double rate, int size);
/// What ring_migration keeps between generations, so that it allocates
/// nothing once it has run: each population's order and its migrants.
struct MigrationScratch {
  Ranking ranking;
  std::vector<std::vector<int>> orders;
  std::vector<std::vector<Individual>> migrants;
};
/// Ring migration: each population in `pops` sends copies of its `count` best
/// individuals to the next one (the last to the first), where they replace the
/// `count` worst. Migrants are taken before any population receives, and each
/// population is ranked once (a population is unchanged until it receives).
/// Returns the individuals ranked (model time, ModelWork::ranked).
long ring_migration(std::span<Population* const> pops, int count, const Sorter& sorter, const RunState& st,
                    MigrationScratch& scratch);
/// Island model period (generations between migrations).
inline constexpr int kIslandPeriod = 5;
/// MAPS: the progress t/T seen by population j of p: (t/T)^γ_j with
/// γ_j = 2^(2j/(p-1) - 1), from 0.5 (fast-converging) to 2 (long-exploring).
double maps_progress(double progress, int j, int p);
/// CEGDA competition period (generations).
inline constexpr int kCegdaPeriod = 5;
/// CEGDA competition: the population whose best is worst is re-initialised
/// around the best population's best (one exact copy, the rest Gaussian
/// neighbours with σ = 5 % of the gene box). Returns the index replaced or -1.
int cegda_compete(std::span<Population* const> pops, const Problem& problem, Rng& rng, const Evaluator& eval);

// ---- Cell: cellular mating (cellular.cpp) ----------------------------------

/// For each pair (parents[2k], parents[2k+1]) the second parent is replaced by
/// the best-ranked individual of the ring neighbourhood {p-2, p-1, p+1, p+2}
/// (indices modulo the size) of the first parent p.
void cellular_mates(std::vector<int>& parents, const Ranking& r);

// ---- Injc: injection (injection.cpp) --------------------------------------

/// Injected individuals: 0 when share = 0, else max(1, round(share * size)), at most size - 1.
int injection_count(double share, int size);
/// Replaces the `count` worst individuals (under `r`) with fresh heuristic individuals.
void inject(Population& pop, const Ranking& r, int count, const Problem& problem, Rng& rng, const Evaluator& eval);

// ---- Rpar: repair (repair.cpp) ----------------------------------------------

/// Repairs an evaluated, infeasible individual in place (a feasible one is
/// left alone); every trial is evaluated and kept only when better.
class Repairer {
 public:
  explicit Repairer(RepairKind kind) : kind_(kind) {}
  void repair(Individual& ind, const Problem& problem, Rng& rng, const Evaluator& eval, const Better& better);
  /// Random repair: re-draws per call.
  static constexpr int kRandomTries = 3;
  /// The work done so far besides the evaluations (model time, ModelWork).
  const RepairWork& work() const { return work_; }

 private:
  RepairKind kind_;
  RepairWork work_;
  Individual trial_, best_;
  std::vector<int> violating_;
};

/// Which control points violate a point-wise constraint (below terrain + safe
/// height, inside a no-fly zone, y outside the mission range).
void violating_points(const Problem& problem, std::span<const double> genes, std::vector<int>& out);

// ---- Anti: antibody (antibody.cpp) ----------------------------------------

/// Demotes the near-duplicates of the dominant genotype in a ranking.
class Antibody {
 public:
  explicit Antibody(double rate) : rate_(rate) {}
  /// Reorders `r` (order, rank, key) in place; its distances are counted into `work`.
  void apply(const Population& pop, const Layout& L, Ranking& r, PairWork& work);

 private:
  double rate_;
  std::vector<int> conc_, cluster_, keep_;
  std::vector<char> demoted_;
};

// ---- Fbcl: forbid clones (clones.cpp) --------------------------------------

/// Replaces every exact duplicate (same genes as an earlier individual) by a
/// mutated copy (one control point moved by N(0, 5 % of its box)), evaluated.
/// Returns the number replaced.
int forbid_clones(Population& pop, const Problem& problem, Rng& rng, const Evaluator& eval);

// ---- Decy: decay factor (decay.cpp) ----------------------------------------

/// g' = before + scale (explored - before), in place in `explored`.
void decay_step(std::span<double> explored, std::span<const double> before, double scale);

// ---- PFIH: local optimiser (pfih.cpp) ---------------------------------------

/// The seven PFIH variants (1..7; 0 = off); docs/operators-other.md.
class Pfih {
 public:
  explicit Pfih(int variant);
  void apply(Population& pop, const Ranking& r, const Problem& problem, const Evaluator& eval, const Better& better);
  /// Individuals it works on for a population of `size`.
  int targets(int size) const;

 private:
  enum Move : unsigned { Insert = 1, Respace = 2, Shortcut = 4 };
  bool top_;
  unsigned moves_;
  int iterations_;
  Individual trial_;
};

}  // namespace evoprog::detail
