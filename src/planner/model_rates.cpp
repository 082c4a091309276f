// The operators' work per individual and generation (reference_individual_s,
// include/evoprog/planner/engine.hpp; docs/speed.md "The operators' work, slot
// by slot"). The table is measured by build/bin/evoprog_operator_rates (the
// on-board GA and each variant of it in one slot, evaluations made nearly
// free) and turned into these numbers by scripts/fit-operator-rates.py; the
// scale and the fixed part are fitted to the wall time of random genomes
// (build/bin/evoprog_model_rows, scripts/fit-model-time.py).
#include <algorithm>
#include <cstddef>
#include <span>

#include "evoprog/planner/engine.hpp"

namespace evoprog {
namespace {

/// One slot value's work per individual: a + b·genes + c·N seconds (N the population size).
struct SlotRate {
  double a, b, c;
};

// scripts/fit-operator-rates.py on evoprog_operator_rates 9 (2026-12-18, quiet machine).
// The on-board GA: 40 individuals, n-point crossover, Gaussian mutation, penalty sort, tournament.
inline constexpr double kIndividualBase = 1.3e-07, kIndividualPerGene = 5.77e-09;
// Differences from the GA, per value of the slot (the GA's own value is 0).
inline constexpr SlotRate kExploit[] = {{0, 0, 0},
                                        {-1.33e-08, 1.03e-09, 0},
                                        {-2.3e-08, 1.59e-10, 0},
                                        {4.85e-08, 4.84e-09, 1.27e-09},
                                        {-2.61e-08, 1.08e-08, 9.23e-10},
                                        {3.22e-08, 1.17e-09, 3.95e-10},
                                        {6.9e-08, 1.8e-09, 0},
                                        {2.01e-08, 2.12e-09, 0},
                                        {1.41e-07, 4.84e-09, 6.09e-10}};
inline constexpr SlotRate kExplore[] = {
    {1.51e-09, 2.2e-09, 0},           {8.77e-09, -6.56e-10, -2.88e-10}, {0, 0, 0},
    {2.22e-08, 1.08e-09, 0},          {7.22e-09, -3.03e-09, 0},         {-2.75e-08, -2.22e-09, -3.05e-10},
    {-6.74e-08, -3.9e-09, -2.69e-10}, {-6.57e-08, -4.63e-09, -2.79e-10}};
// The non-dominated sort's row refitted after its O(N log N) fronts (2026-12-22,
// evoprog_operator_rates 7 on the Zen 5; it was {6.14e-07, 6.7e-10, 6.6e-09}).
inline constexpr SlotRate kSo[] = {
    {0, 0, 0}, {9.89e-08, 1.25e-10, 0}, {8.14e-08, -1.71e-10, 0}, {7.27e-08, -2.09e-10, 0}};
inline constexpr SlotRate kSe[] = {
    {-1.12e-08, 3.82e-10, -3.37e-10}, {0, 0, 0}, {3.62e-08, 5.37e-10, 4.36e-10}, {1.53e-08, -4.18e-11, 0}};

// In a real run the same operators cost kTableScale times the table: the
// evaluations between them evict their data from the caches, and the scale
// also carries the rest of a generation that the four slots leave out
// (replacement, elitism, prematurity tests, migration, ...). Fitted with the
// other rates to the wall time of random genomes (scripts/fit-model-time.py).
inline constexpr double kTableScale = 1.72;

double slot_s(std::span<const SlotRate> table, std::size_t value, double genes, double size) {
  const SlotRate& r = table[std::min(value, table.size() - 1)];
  return r.a + r.b * genes + r.c * size;
}

// BM_Rank (bench/bench_sort.cpp): the penalty sort's rank() per individual,
// 6.6-7.2 ns at 40-400 individuals; the other sorts cost their kSo row more.
inline constexpr double kPenaltyRankS = 7e-9;

}  // namespace

double reference_rank_s(const PlannerSpec& spec, int genes) {
  const double g = genes, size = population_size(spec);
  const double rank = kPenaltyRankS + slot_s(kSo, static_cast<std::size_t>(spec.sort), g, size);
  return kTableScale * std::max(rank, kPenaltyRankS);
}

double reference_individual_s(const PlannerSpec& spec, int genes) {
  const double g = genes, size = population_size(spec);
  const double table = kIndividualBase + kIndividualPerGene * g +
                       slot_s(kExploit, static_cast<std::size_t>(spec.exploit), g, size) +
                       slot_s(kExplore, static_cast<std::size_t>(spec.explore), g, size) +
                       slot_s(kSo, static_cast<std::size_t>(spec.sort), g, size) +
                       slot_s(kSe, static_cast<std::size_t>(spec.selection), g, size);
  return kTableScale * std::max(table, 0.1 * kIndividualBase);  // no slot makes it free
}

}  // namespace evoprog
