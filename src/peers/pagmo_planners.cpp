// pagmo2's algorithms as peer planners (docs/spso.md, "pagmo2 peers"): a
// pagmo user-defined problem over the Layout box of our Problem, scored by our
// smoother and cost model with constraints as a penalty, under an exact
// evaluation budget.
#include "evoprog/peers/pagmo_planners.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"
#include "evoprog/planner/problem.hpp"

namespace evoprog {
namespace {

// Thrown by the problem when the budget is used up: it ends pagmo's evolve
// mid-generation, so a run never exceeds its evaluations or its time.
struct BudgetReached {
  PlanStatus status;
};

// What the runs of one plan share: the problem, the budget, the count and the
// best path seen (pagmo copies the user-defined problem, so it holds a pointer).
struct Tracker {
  const Problem* problem = nullptr;
  long max_evaluations = 0;
  double max_seconds = 0;
  std::chrono::steady_clock::time_point t0;
  const std::function<bool()>* cancel = nullptr;
  const StopRule* rule = nullptr;  // PlanBudget::stop, checked before each evaluation
  long np = 1, per_gen = 1;        // generations for the rule: (evaluations - np) / per_gen
  long evaluations = 0;
  Problem::Workspace ws;
  std::vector<double> genes, best_genes;
  Evaluation eval, best;
  bool have_best = false;

  double score(const pagmo::vector_double& x) {
    if (evaluations >= max_evaluations) throw BudgetReached{PlanStatus::Evaluations};
    if (max_seconds > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= max_seconds)
      throw BudgetReached{PlanStatus::Time};
    if (cancel && *cancel && (evaluations & 255) == 0 && (*cancel)()) throw BudgetReached{PlanStatus::Cancelled};
    if (rule && !rule->empty()) {
      RunProgress p;
      p.generation = static_cast<int>(std::min<long>(std::max<long>(0, evaluations - np) / per_gen, 2147483647L));
      p.evaluations = evaluations;
      p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (have_best) p.best_fitness = best.fitness, p.best_success = best.success;
      if (const auto s = rule->check(p)) throw BudgetReached{*s};
    }
    genes.assign(x.begin(), x.end());
    problem->canonicalize(genes);
    problem->evaluate(genes, ws, eval);
    ++evaluations;
    if (!have_best || better_path(eval, best)) {
      best = eval;
      best_genes = genes;
      have_best = true;
    }
    const double f = eval.fitness + kPagmoPenalty * eval.g.total();
    return std::isfinite(f) ? f : 1e300;
  }
};

// The pagmo user-defined problem: one objective, box bounds = the Layout box.
struct Udp {
  std::shared_ptr<Tracker> t;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {t->score(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const Layout& L = t->problem->layout();
    return {L.lo, L.hi};
  }
  std::string get_name() const { return "evoprog path"; }
};

// One pagmo algorithm with its population size and evaluations per generation.
struct AlgoInfo {
  const char* name;
  const char* description;
  int population;
  int evals_per_individual;  // evaluations per generation = population x this (sea: 1 a generation)
};

constexpr AlgoInfo kAlgos[] = {
    {"de", "pagmo2 differential evolution, DE/rand/1/exp (Storn & Price 1997)", 40, 1},
    {"sade", "pagmo2 self-adaptive DE, jDE (Brest et al. 2006)", 40, 1},
    {"de1220", "pagmo2 de1220 (pDE): self-adaptive F, CR and mutation variant (8 variants)", 40, 1},
    {"pso", "pagmo2 particle swarm, constriction, lbest ring (Poli et al. 2007)", 40, 1},
    {"pso_gen", "pagmo2 generational particle swarm (Poli et al. 2007)", 40, 1},
    {"gwo", "pagmo2 grey wolf optimizer (Mirjalili et al. 2014)", 40, 1},
    {"sga", "pagmo2 simple genetic algorithm: exponential crossover, polynomial mutation, tournament", 40, 1},
    {"cmaes", "pagmo2 CMA-ES (Hansen 2006)", 16, 1},
    {"xnes", "pagmo2 exponential natural evolution strategies (Glasmachers et al. 2010)", 16, 1},
    {"bee_colony", "pagmo2 artificial bee colony (Karaboga & Basturk 2007)", 20, 2},
    {"sea", "pagmo2 (N+1)-EA simple evolutionary algorithm", 10, 0},
};

pagmo::algorithm make_algorithm(const std::string& name, unsigned gen, unsigned seed) {
  // ftol = xtol = 0: no early stop on convergence, the budget ends the run.
  if (name == "de") return pagmo::algorithm{pagmo::de(gen, 0.8, 0.9, 2u, 0.0, 0.0, seed)};
  if (name == "sade") return pagmo::algorithm{pagmo::sade(gen, 2u, 1u, 0.0, 0.0, false, seed)};
  if (name == "de1220")
    return pagmo::algorithm{
        pagmo::de1220(gen, pagmo::de1220_statics<void>::allowed_variants, 1u, 0.0, 0.0, false, seed)};
  if (name == "pso") return pagmo::algorithm{pagmo::pso(gen, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
  if (name == "pso_gen") return pagmo::algorithm{pagmo::pso_gen(gen, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
  if (name == "gwo") return pagmo::algorithm{pagmo::gwo(gen, seed)};
  if (name == "sga")
    return pagmo::algorithm{pagmo::sga(gen, 0.9, 1.0, 0.02, 1.0, 2u, "exponential", "polynomial", "tournament", seed)};
  if (name == "cmaes") return pagmo::algorithm{pagmo::cmaes(gen, -1, -1, -1, -1, 0.5, 0.0, 0.0, false, true, seed)};
  if (name == "xnes") return pagmo::algorithm{pagmo::xnes(gen, -1, -1, -1, -1, 0.0, 0.0, false, true, seed)};
  if (name == "bee_colony") return pagmo::algorithm{pagmo::bee_colony(gen, 20u, seed)};
  if (name == "sea") return pagmo::algorithm{pagmo::sea(gen, seed)};
  throw ConfigError("unknown pagmo2 algorithm '" + name + "'");
}

// The #CP rule and smoother of the on-board GA (registry "ga": Per10, cubic
// B-spline), unless the cost model fixes them (SPSO: 10 points, polyline).
constexpr ControlPointRule kPeerControlPoints = ControlPointRule::Per10;
constexpr SmootherKind kPeerSmoother = SmootherKind::BSpline;

class PagmoPlanner final : public PathPlanner {
 public:
  explicit PagmoPlanner(const AlgoInfo& a) : info_(a) {}
  std::string name() const override { return std::string("pagmo-") + info_.name; }

  PlanOutcome plan(const std::shared_ptr<const CostModel>& cost, std::uint64_t seed,
                   const PlanBudget& budget) const override {
    const auto t0 = std::chrono::steady_clock::now();
    const Mission& ms = cost->mission();
    PlannerSpec rule;
    rule.control_points = kPeerControlPoints;
    const Problem problem(cost, control_point_count(rule, ms.length() / ms.unit()), kPeerSmoother);

    auto tr = std::make_shared<Tracker>();
    tr->problem = &problem;
    tr->max_evaluations = budget.extra.max_evaluations > 0 ? budget.extra.max_evaluations : kPagmoDefaultEvaluations;
    tr->max_seconds = budget.extra.max_seconds;
    if (budget.ending && budget.ending->kind == EndKind::Time)
      tr->max_seconds =
          tr->max_seconds > 0 ? std::min(tr->max_seconds, budget.ending->seconds) : budget.ending->seconds;
    tr->t0 = t0;
    tr->cancel = &budget.cancel;

    const long np = std::min<long>(info_.population, tr->max_evaluations);
    // Generations from the budget: what remains after the first population,
    // by the evaluations of one generation; a generation budget (extra or an
    // ending override) caps it. The tracker stops the run at the exact budget.
    const long per_gen = info_.evals_per_individual == 0 ? 1 : np * info_.evals_per_individual;
    tr->rule = &budget.stop;
    tr->np = np;
    tr->per_gen = per_gen;
    long gens = std::max<long>(1, (tr->max_evaluations - np + per_gen - 1) / per_gen);
    if (budget.ending && budget.ending->kind == EndKind::Generations) gens = std::max(1, budget.ending->generations);
    if (budget.extra.max_generations > 0) gens = std::min<long>(gens, budget.extra.max_generations);
    gens = std::min<long>(gens, 100000000L);

    PlanStatus status = PlanStatus::Generations;
    try {
      pagmo::problem prob{Udp{tr}};
      pagmo::population pop{prob, static_cast<pagmo::population::size_type>(np),
                            static_cast<unsigned>(derive_seed(seed, {0x504F50ULL}) & 0xffffffffULL)};
      pagmo::algorithm algo = make_algorithm(info_.name, static_cast<unsigned>(gens),
                                             static_cast<unsigned>(derive_seed(seed, {0x414C47ULL}) & 0xffffffffULL));
      pop = algo.evolve(pop);
      if (tr->evaluations >= tr->max_evaluations) status = PlanStatus::Evaluations;
    } catch (const BudgetReached& b) {
      status = b.status;
    }

    PlanOutcome out;
    if (!tr->have_best) throw ConfigError(name() + ": the budget allows no evaluation");
    problem.control_points(tr->best_genes, out.control_points);
    problem.smoother().smooth(out.control_points, out.waypoints);
    out.eval = tr->best;
    out.evaluations = tr->evaluations;
    out.generations = static_cast<int>(std::min<long>(gens, info_.evals_per_individual == 0
                                                                ? tr->evaluations - np
                                                                : std::max<long>(0, tr->evaluations - np) / per_gen));
    out.status = status;
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

 private:
  AlgoInfo info_;
};

}  // namespace

std::vector<NamedPlanner> pagmo_planners() {
  std::vector<NamedPlanner> out;
  for (const AlgoInfo& a : kAlgos) {
    NamedPlanner p;
    p.name = std::string("pagmo-") + a.name;
    p.description = a.description;
    p.peer = std::make_shared<const PagmoPlanner>(a);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace evoprog
