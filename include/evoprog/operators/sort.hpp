#pragma once
// Constraint-handling sorts (genome So, So_param; paper section III.B, Fig.
// "sorting operators"): they order a population best first.
#include <memory>
#include <span>
#include <vector>

#include "evoprog/operators/context.hpp"
#include "evoprog/search/population.hpp"
#include "evoprog/search/spec.hpp"

namespace evoprog {

/// A population ordered by a sort: order[0] is the best individual; key[i] is
/// individual i's scalar cost under the sort (lower is better; used by
/// fitness-proportional selection); rank[i] its place in the order.
struct Ranking {
  std::vector<int> order, rank;
  std::vector<double> key;
};

/// Orders individuals under one constraint-handling rule. A sorter keeps
/// scratch (and the α-level sort its scales) between ranks, so it belongs to
/// one planner run on one thread.
class Sorter {
 public:
  virtual ~Sorter() = default;
  /// Fills r for `pop` (all evaluated).
  virtual void rank(std::span<const Individual> pop, const RunState& st, Ranking& r) const = 0;
  /// True when `a` is strictly better than `b` (one-to-one replacements).
  virtual bool better(const Evaluation& a, const Evaluation& b, const RunState& st) const = 0;
};

/// The sort of a spec's So and So_param.
std::unique_ptr<Sorter> make_sorter(SortKind kind, int param);

/// Penalty coefficient r_k(t) = C·s(t/T), C in {1000, 5000}, s in {linear,
/// sigmoid, square, cube} (genome.md, So_param of the penalty function).
double penalty_coefficient(int param, double progress);

}  // namespace evoprog
