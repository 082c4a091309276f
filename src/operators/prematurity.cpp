// Case1 prematurity tests: evolutionary stagnation (Yang 2015, best unchanged
// for n generations), population homogenisation (n % of the individuals the
// same, paper ref. "2000The") and goal achievement (paper section III.E).
#include <array>

#include "evoprog/evaluation/evaluation.hpp"
#include "other_operators.hpp"

namespace evoprog::detail {

int stagnation_generations(int param) { return std::array{3, 5, 10, 20}[param & 3]; }
double homogenisation_share(int param) { return std::array{0.5, 0.6, 0.8, 0.9}[param & 3]; }
double goal_factor(int param) { return std::array{1.3, 1.2, 1.15, 1.1}[param & 3]; }

bool premature(PrematureKind kind, int param, const Population& pop, int best, const Layout& L, PrematurityState& st) {
  if (kind == PrematureKind::None || pop.empty()) return false;
  const Individual& b = pop[best];
  // The record (best so far since the population's (re)start) and the stagnation count.
  if (!st.have_record || better_path(b.eval, st.record)) {
    st.record = b.eval;
    st.have_record = true;
    st.stagnant = 0;
  } else {
    ++st.stagnant;
  }
  if (b.eval.success && !st.have_goal_ref) {
    st.goal_ref = b.eval.fitness;
    st.have_goal_ref = true;
  }
  switch (kind) {
    case PrematureKind::None:
      return false;
    case PrematureKind::Stagnation:
      return st.stagnant >= stagnation_generations(param);
    case PrematureKind::Homogenisation: {
      int near = 0;
      PairWork work;  // not counted in model time (n distances per generation)
      for (const auto& ind : pop)
        if (genes_near(L, ind.genes, b.genes, kNearDistance, work)) ++near;
      return static_cast<double>(near) / static_cast<double>(pop.size()) > homogenisation_share(param);
    }
    case PrematureKind::Goal:
      // The first success F1 of the population sets the scale; the goal is
      // reached when the best success has improved on it by the factor c:
      // c * F <= F1 (fitness is lower-is-better and positive).
      return b.eval.success && st.have_goal_ref && goal_factor(param) * b.eval.fitness <= st.goal_ref;
  }
  return false;
}

}  // namespace evoprog::detail
