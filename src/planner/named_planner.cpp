#include "evoprog/planner/named_planner.hpp"

#include <fmt/format.h>

#include "evoprog/core/error.hpp"
#include "evoprog/planner/genome.hpp"

namespace evoprog {
namespace {

/// The paper's "original planner", the on-board GA that EP starts from
/// (section V; Roberge et al. 2018): 40 individuals, 100 generations,
/// cubic B-spline, penalty sort, 10 % elitism, binary tournament, one-point
/// crossover keeping both children, Gaussian mutation.
PlannerSpec ga_spec() {
  PlannerSpec s;
  s.control_points = ControlPointRule::Per10;
  s.populations = 0;  // 1
  s.individuals = 3;  // 40
  s.smoother = SmootherKind::BSpline;
  s.sort = SortKind::Penalty;
  s.sort_param = 0;  // linear, C = 1000
  s.elitism = 2;     // 10 %
  s.rank = RankKind::Linear;
  s.selection = SelectionKind::Tournament;
  s.selection_param = 1;  // size 2
  s.exploit = ExploitKind::NPoint;
  s.exploit_param = 0;  // one point
  s.twins = true;
  s.explore = ExploreKind::Gaussian;
  s.explore_param = 1;  // p_m = 0.1
  s.infer = true;
  s.end = EndKind::Generations;
  s.end_param = 4;  // 100 generations
  return s;
}

/// The comparison planners share the GA's budget (section V.B: "uniform
/// evolution generations and population size"): 40 individuals, 100
/// generations, cubic B-spline, penalty sort.
PlannerSpec comparison_base() {
  PlannerSpec s = ga_spec();
  s.elitism = 0;
  s.twins = false;
  s.infer = true;
  return s;
}

/// CIPSO (Shao et al. 2020): PSO with the c1/c2 schedule (eqs. `PSO`,
/// `c1_c2`) and the population updating strategy (eq. `PUS`).
PlannerSpec cipso_spec() {
  PlannerSpec s = comparison_base();
  s.exploit = ExploitKind::Pso;
  s.exploit_param = 0;  // c_max 2.5, c_min 0.5
  s.explore = ExploreKind::Pus;
  s.explore_param = 1;  // a = 0.02 of the box
  return s;
}

/// JADE (Zhang & Sanderson 2009): DE/current-to-pbest/1 with archive and
/// adaptive F and CR; the operator lies outside the 64-bit genome.
PlannerSpec jade_spec() {
  PlannerSpec s = comparison_base();
  s.exploit = ExploitKind::JadeCurrentToPBest;
  s.exploit_param = 0;  // p = 0.05, with archive
  s.explore = ExploreKind::None;
  return s;
}

/// CIPDE (Pan et al. 2020): DE/rand/1 with binomial crossover (eqs.
/// `DE/rand/1_1`..`_3`) and collective information for stagnant individuals
/// (eqs. `CUU`, `CINF`, `collective_vector`, `w_k`).
PlannerSpec cipde_spec() {
  PlannerSpec s = comparison_base();
  s.selection = SelectionKind::Tournament;
  s.selection_param = 0;  // uniform random base vectors
  s.exploit = ExploitKind::DeRand1;
  s.exploit_param = 0;  // F 0.5, CR 0.9
  s.explore = ExploreKind::Cinf;
  s.explore_param = 1;  // stagnation threshold 3
  return s;
}

/// mWPS (YongBo et al. 2017): the wolf pack's safari toward the best scout,
/// with the weakest wolves renewed (injection).
PlannerSpec mwps_spec() {
  PlannerSpec s = comparison_base();
  s.exploit = ExploitKind::Safari;
  s.exploit_param = 1;  // N(0, 0.02 box) disturbances, step 0.5 Δl
  s.explore = ExploreKind::None;
  s.injection = 1;  // 10 %
  return s;
}

/// HSGWO-MSOS (Qu et al. 2020): MSOS commensalism for exploitation and the
/// simplified grey wolf optimiser for exploration. SGWO moves each wolf around
/// the leader, X_α − A·D (the encircling equation of GWO, Mirjalili et al.
/// 2014, that SGWO simplifies to one leader), and as in every phase of SOS a
/// move is kept only when it improves the organism (Infer = 0).
PlannerSpec hsgwo_spec() {
  PlannerSpec s = comparison_base();
  s.selection = SelectionKind::Tournament;
  s.selection_param = 0;  // uniform random partners
  s.exploit = ExploitKind::Commensalism;
  s.exploit_param = 0;  // r ~ U(-1, 1)
  s.twins = true;
  s.explore = ExploreKind::Sgwo;
  s.explore_param = 2;  // G_best - A·D on every child
  s.infer = false;      // greedy, as SOS
  return s;
}

}  // namespace

PlannerSpec onboard_ga_spec() { return ga_spec(); }

const std::vector<NamedPlanner>& builtin_planners() {
  static const std::vector<NamedPlanner> list = [] {
    std::vector<NamedPlanner> v = {
        {"ga", "the on-board genetic algorithm (Roberge et al. 2018), EP's original planner", ga_spec()},
        {"cipso", "PSO with CIPSO's c1/c2 schedule and population updating strategy (Shao et al. 2020)", cipso_spec()},
        {"jade", "adaptive DE, current-to-pbest/1 with archive (Zhang & Sanderson 2009)", jade_spec()},
        {"cipde", "DE/rand/1 with collective information against stagnation (Pan et al. 2020)", cipde_spec()},
        {"mwps", "modified wolf pack search: safari toward the best scout (YongBo et al. 2017)", mwps_spec()},
        {"hsgwo", "HSGWO-MSOS: commensalism and simplified grey wolf optimiser (Qu et al. 2020)", hsgwo_spec()},
        // HHPSO (section V.B): the planner EP evolved over many scenarios "with
        // uniform evolution generations and population size", rebuilt by
        // scripts/build-general-planner.sh (100 scenarios: ten presets, seeds
        // 101-110; one population of 40, 100 generations held by --fix; output in
        // examples/general-planner.json). Both run under the limit they were
        // evolved with: 100 000 evaluations and 5·E_t = 50 ms of model time.
        {"hhpso",
         "general planner evolved by EP over 100 scenarios of ten presets, 40 individuals x 100 generations "
         "(scripts/build-general-planner.sh)",
         decode(0x07247983b43019b5ULL), StopCondition{.max_evaluations = 100000, .max_seconds = 0.05},
         ClockKind::Model},
        // The registry's hhpso until 2026-12-16: EP over 20 scenarios of case1..case4
        // (seeds 101-105), every genome field free (scripts/build-hhpso.sh,
        // examples/hhpso-planner.json).
        {"hhpso-cases",
         "general planner evolved by EP over 20 scenarios of case1..case4, population and generations free "
         "(scripts/build-hhpso.sh; the hhpso until 2026-12-16)",
         decode(0x1da03d11352c0618ULL), StopCondition{.max_evaluations = 100000, .max_seconds = 0.05},
         ClockKind::Model},
    };
    return v;
  }();
  return list;
}

std::shared_ptr<const PathPlanner> make_path_planner(const NamedPlanner& p) {
  if (p.peer) return p.peer;
  return std::make_shared<const GenomePlanner>(p.name, p.spec, p.limit, p.clock);
}

}  // namespace evoprog
