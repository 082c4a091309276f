#pragma once
// What every operator receives besides the population: the problem (read
// only), the run's random engine, and where the run stands.
#include "evoprog/core/rng.hpp"
#include "evoprog/search/problem.hpp"

namespace evoprog {

/// Where a run stands; progress t/T drives the schedules of the paper's
/// operators (penalty r_k(t), α(t), c1/c2, SGWO's a, non-uniform mutation).
struct RunState {
  int generation = 0;   ///< t, generations completed
  int horizon = 100;    ///< T, the expected number of generations
  double progress = 0;  ///< t / T in [0, 1] (by time for a time-limited run)
  long evaluations = 0;
};

/// The repair's (Rpar) own work, besides its evaluations, for model time:
/// genes of control points scanned for violations plus genes of trials
/// copied and put back into the representation, and control points moved or
/// redrawn.
struct RepairWork {
  double genes = 0;
  double moves = 0;
};

/// The read-only problem, the run's engine and its state.
struct OperatorContext {
  const Problem& problem;
  Rng& rng;
  const RunState& state;
  Problem::Workspace& workspace;
};

}  // namespace evoprog
