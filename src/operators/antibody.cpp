// Anti: antibody pressure against the domination of one genotype, after the
// concentration rule of immune genetic algorithms (paper section IV.A, Table
// "other operators"): the near-duplicates of the most concentrated genotype
// lose their place in the ranking.
#include <algorithm>
#include <cmath>
#include <limits>

#include "other_operators.hpp"

namespace evoprog::detail {

void Antibody::apply(const Population& pop, const Layout& L, Ranking& r, PairWork& work) {
  const int n = static_cast<int>(pop.size());
  if (!(rate_ > 0) || n < 3) return;
  // Concentration: how many others are within kNearDistance of each individual.
  conc_.assign(n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (genes_near(L, pop[i].genes, pop[j].genes, kNearDistance, work)) ++conc_[i], ++conc_[j];
  int c = 0;
  for (int i = 1; i < n; ++i)
    if (conc_[i] > conc_[c] || (conc_[i] == conc_[c] && r.rank[i] < r.rank[c])) c = i;
  if (conc_[c] == 0) return;
  // The dominant genotype's cluster, best ranked first; its best member keeps
  // its place, the next `count` members are moved to the end of the order.
  cluster_.clear();
  for (int i = 0; i < n; ++i)
    if (i == c || genes_near(L, pop[i].genes, pop[c].genes, kNearDistance, work)) cluster_.push_back(i);
  std::sort(cluster_.begin(), cluster_.end(), [&](int a, int b) { return r.rank[a] < r.rank[b]; });
  const int count =
      std::min(std::max(1, static_cast<int>(std::lround(rate_ * n))), static_cast<int>(cluster_.size()) - 1);
  if (count <= 0) return;
  demoted_.assign(n, 0);
  for (int k = 1; k <= count; ++k) demoted_[cluster_[k]] = 1;
  keep_.clear();
  for (int i : r.order)
    if (!demoted_[i]) keep_.push_back(i);
  for (int i : r.order)
    if (demoted_[i]) keep_.push_back(i);
  r.order.swap(keep_);
  for (int k = 0; k < n; ++k) r.rank[r.order[k]] = k;
  // Fitness-proportional selection reads the key: demoted ones get the worst finite key.
  if (static_cast<int>(r.key.size()) == n) {
    double worst = -std::numeric_limits<double>::infinity();
    for (double v : r.key)
      if (std::isfinite(v)) worst = std::max(worst, v);
    if (std::isfinite(worst))
      for (int i = 0; i < n; ++i)
        if (demoted_[i]) r.key[i] = worst;
  }
}

}  // namespace evoprog::detail
