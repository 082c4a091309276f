#pragma once
// pagmo2 (ESA's optimisation library, Biscani & Izzo 2020, Debian libpagmo-dev)
// as peer planners: its single-objective algorithms over our control-point
// genes, through our smoother and our cost model (docs/spso.md, "pagmo2 peers").
// Built only when pagmo2 is found (EVOPROG_HAVE_PAGMO).
#include <vector>

#include "evoprog/planner/named_planner.hpp"

namespace evoprog {

/// The pagmo-NAME registry entries (de, sade, de1220, pso, pso_gen, gwo, sga,
/// cmaes, xnes, bee_colony, sea), each a peer planner.
std::vector<NamedPlanner> pagmo_planners();

/// Evaluations of one pagmo run when the budget sets none: the on-board GA's
/// 40 individuals x 100 generations.
inline constexpr long kPagmoDefaultEvaluations = 4000;
/// The penalty of the pagmo adapter's objective: F + C · (total violation),
/// the penalty sort's C at the end of a run (src/operators/sort.cpp).
inline constexpr double kPagmoPenalty = 1000.0;

}  // namespace evoprog
