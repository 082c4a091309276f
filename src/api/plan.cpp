#include "evoprog/api/plan.hpp"

#include "evoprog/core/rng.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/programmer.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/report/planner_file.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {

ResolvedPlanner resolve_planner(const PlannerChoice& choice) {
  ResolvedPlanner r;
  if (!choice.planner_file.empty()) {
    // An evolved planner runs as it was evolved: under its run limit and clock.
    const PlannerFile pf = load_planner_file(choice.planner_file);
    r.name = pf.name;
    r.genome = genome_to_string(pf.genome);
    r.planner = std::make_shared<const GenomePlanner>(pf.name, decode(pf.genome), run_limit(pf.options),
                                                      run_clock(pf.options), pf.options.model_rates);
  } else if (choice.genome) {
    r.name = "genome";
    r.genome = genome_to_string(*choice.genome);
    r.planner = std::make_shared<const GenomePlanner>("genome", decode(*choice.genome));
  } else {
    const NamedPlanner& np = find_planner(choice.name);
    r.name = np.name;
    if (!np.is_peer() && encodable(np.spec)) r.genome = genome_to_string(encode(np.spec));
    r.planner = make_path_planner(np);
  }
  return r;
}

std::uint64_t plan_run_seed(std::uint64_t user_seed) { return derive_seed(user_seed, {0x504C414EULL}); }

PlanResult plan(const ResolvedPlanner& planner, const std::shared_ptr<const CostModel>& cost,
                const std::string& scenario_name, std::uint64_t seed, const PlanBudget& budget) {
  // The deadline also reaches a peer planner, which polls `cancel` between its iterations.
  PlanBudget b = budget;
  Deadline deadline = Deadline::after(Deadline::Clock::now(), budget.deadline_s);
  if (deadline.set())
    b.cancel = [&deadline, cancel = budget.cancel] { return deadline.check() || (cancel && cancel()); };
  PlanOutcome o = planner.planner->plan(cost, plan_run_seed(seed), b);
  if (o.status == PlanStatus::Cancelled && deadline.expired()) o.status = PlanStatus::Deadline;
  PlanResult r;
  r.scenario = scenario_name;
  r.planner_name = planner.name;
  r.genome = planner.genome;
  r.seed = seed;
  r.control_points = o.control_points;
  r.waypoints = o.waypoints;
  r.eval = o.eval;
  r.evaluations = o.evaluations;
  r.generations = o.generations;
  r.time_s = o.wall_s;
  r.model_time_s = o.model_s;
  r.status = to_string(o.status);
  return r;
}

PlanResult plan(const PlanRequest& request) {
  auto scenario = request.scenario ? request.scenario : std::make_shared<const Scenario>(default_scenario());
  auto cost = make_cost_model(std::make_shared<const Mission>(scenario));
  return plan(resolve_planner(request.planner), cost, scenario->name, request.seed, request.budget);
}

}  // namespace evoprog
