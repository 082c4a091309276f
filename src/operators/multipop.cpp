// Whole-population operators: Case2 reset / adjust and Case3 restart
// (re-initialisation), ring migration (Mgrt; island model, Alba & Troya 1999),
// MAPS-style specialised progress schedules (Yang 2015a) and CEGDA-style
// competition between populations (Lu 2005). Designs: docs/operators-other.md.
#include <algorithm>
#include <array>
#include <cmath>

#include "evoprog/evaluation/evaluation.hpp"
#include "evoprog/operators/init.hpp"
#include "other_operators.hpp"

namespace evoprog::detail {

double similarity_threshold(int param) { return std::array{0.80, 0.85, 0.90, 0.95}[param & 3]; }

void reinitialise(Population& pop, int keep, const Problem& problem, Rng& rng, const Evaluator& eval) {
  if (keep > 0) std::swap(pop[0], pop[keep]);
  for (std::size_t i = keep >= 0 ? 1 : 0; i < pop.size(); ++i) {
    Individual& ind = pop[i];
    heuristic_individual(problem, rng, ind.genes);
    ind.forget();
    eval(ind);
  }
}

void adjust_population(Population& pop, const Ranking& r, const Problem& problem, Rng& rng, const Evaluator& eval) {
  const int n = static_cast<int>(pop.size());
  for (int k = n - n / 2; k < n; ++k) {
    Individual& ind = pop[r.order[k]];
    heuristic_individual(problem, rng, ind.genes);
    ind.forget();
    eval(ind);
  }
}

int migrant_count(double rate, int size) {
  if (!(rate > 0) || size < 2) return 0;
  return std::clamp(static_cast<int>(std::lround(rate * size)), 1, size - 1);
}

long ring_migration(std::span<Population* const> pops, int count, const Sorter& sorter, const RunState& st,
                    MigrationScratch& scratch) {
  const int p = static_cast<int>(pops.size());
  if (p < 2 || count <= 0) return 0;
  // Every population's order and migrants first, so that one generation moves
  // each individual by one step of the ring only. A population receives after
  // it was ranked and is not ranked again: it has not changed in between, so
  // its order is the one a second rank would give (the sorts are deterministic).
  scratch.orders.resize(static_cast<std::size_t>(p));
  scratch.migrants.resize(static_cast<std::size_t>(p));
  long ranked = 0;
  for (int i = 0; i < p; ++i) {
    const Population& pop = *pops[i];
    sorter.rank(pop, st, scratch.ranking);
    ranked += static_cast<long>(pop.size());
    scratch.orders[i].assign(scratch.ranking.order.begin(), scratch.ranking.order.end());
    const int c = std::max(0, std::min(count, static_cast<int>(pop.size()) - 1));
    auto& out = scratch.migrants[i];
    out.resize(static_cast<std::size_t>(c));  // assigned below: the genes keep their capacity
    for (int k = 0; k < c; ++k) out[k] = pop[scratch.ranking.order[k]];
  }
  for (int i = 0; i < p; ++i) {
    const int j = (i + 1) % p;
    Population& dst = *pops[j];
    const std::vector<int>& order = scratch.orders[j];
    const int n = static_cast<int>(dst.size());
    const int c = std::min(static_cast<int>(scratch.migrants[i].size()), n - 1);
    for (int k = 0; k < c; ++k) dst[order[n - 1 - k]] = scratch.migrants[i][k];
  }
  return ranked;
}

double maps_progress(double progress, int j, int p) {
  if (p < 2) return progress;
  const double gamma = std::exp2(2.0 * j / (p - 1) - 1.0);
  return std::pow(std::clamp(progress, 0.0, 1.0), gamma);
}

int cegda_compete(std::span<Population* const> pops, const Problem& problem, Rng& rng, const Evaluator& eval) {
  const int p = static_cast<int>(pops.size());
  if (p < 2) return -1;
  int best_pop = 0, worst_pop = 0;
  std::vector<int> bests(p);
  for (int i = 0; i < p; ++i) {
    bests[i] = best_index(*pops[i]);
    const Evaluation& e = (*pops[i])[bests[i]].eval;
    if (better_path(e, (*pops[best_pop])[bests[best_pop]].eval)) best_pop = i;
    if (better_path((*pops[worst_pop])[bests[worst_pop]].eval, e)) worst_pop = i;
  }
  if (best_pop == worst_pop) return -1;
  const Individual leader = (*pops[best_pop])[bests[best_pop]];
  const Layout& L = problem.layout();
  Population& loser = *pops[worst_pop];
  for (std::size_t i = 0; i < loser.size(); ++i) {
    Individual& ind = loser[i];
    ind.genes = leader.genes;
    ind.forget();
    if (i == 0) {
      ind.eval = leader.eval;
      continue;
    }
    for (std::size_t k = 0; k < ind.genes.size(); ++k) ind.genes[k] += rng.normal(0.0, 0.05 * (L.hi[k] - L.lo[k]));
    problem.canonicalize(ind.genes);
    eval(ind);
  }
  return worst_pop;
}

}  // namespace evoprog::detail
