// Normalised gene distance shared by homogenisation (Case1), similarity (Case2)
// and antibodies (Anti); design of this project (docs/operators-other.md).
#include <cmath>

#include "evoprog/evaluation/evaluation.hpp"
#include "other_operators.hpp"

namespace evoprog::detail {

namespace {

/// Gene k's share of the distance, min(1, |a_k - b_k| / box_k) (0 for a gene without a box).
inline double gene_term(const Layout& L, std::span<const double> a, std::span<const double> b, std::size_t k) {
  const double box = L.hi[k] - L.lo[k];
  return box > 0 ? std::min(1.0, std::abs(a[k] - b[k]) / box) : 0.0;
}

}  // namespace

double gene_distance(const Layout& L, std::span<const double> a, std::span<const double> b) {
  const std::size_t g = std::min(a.size(), b.size());
  if (g == 0) return 0;
  double s = 0;
  for (std::size_t k = 0; k < g; ++k) s += gene_term(L, a, b, k);
  return s / static_cast<double>(g);
}

bool genes_near(const Layout& L, std::span<const double> a, std::span<const double> b, double threshold,
                PairWork& work) {
  ++work.pairs;
  const std::size_t g = std::min(a.size(), b.size());
  if (g == 0) return 0.0 < threshold;
  const double n = static_cast<double>(g), bound = threshold * n;
  double s = 0;
  for (std::size_t k = 0; k < g; ++k) {
    s += gene_term(L, a, b, k);
    // s >= bound is the cheap test; the quotient is gene_distance's own, so
    // the answer is its answer (a larger sum only gives a larger quotient).
    if (s >= bound && !(s / n < threshold)) {
      work.genes += static_cast<long>(k + 1);
      return false;
    }
  }
  work.genes += static_cast<long>(g);
  return s / n < threshold;
}

int best_index(const Population& pop) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(pop.size()); ++i)
    if (better_path(pop[i].eval, pop[best].eval)) best = i;
  return best;
}

}  // namespace evoprog::detail
