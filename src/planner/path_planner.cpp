#include "evoprog/planner/path_planner.hpp"

#include <algorithm>
#include <chrono>

namespace evoprog {

namespace {
template <class T>
T min_set(T a, T b) {
  if (a <= 0) return b;
  if (b <= 0) return a;
  return std::min(a, b);
}
}  // namespace

StopCondition tighter(const StopCondition& a, const StopCondition& b) {
  StopCondition c{min_set(a.max_generations, b.max_generations), min_set(a.max_evaluations, b.max_evaluations),
                  min_set(a.max_seconds, b.max_seconds)};
  // The bound on seconds holds if the one that is taken holds (both, when equal).
  c.seconds_hold =
      (c.max_seconds == a.max_seconds && a.seconds_hold) || (c.max_seconds == b.max_seconds && b.seconds_hold);
  return c;
}

GenomePlanner::GenomePlanner(std::string name, const PlannerSpec& spec, const StopCondition& limit, ClockKind clock,
                             const ModelRates& rates)
    : name_(std::move(name)), spec_(spec), limit_(limit), clock_(clock), rates_(rates) {}

PlanOutcome GenomePlanner::plan(const std::shared_ptr<const CostModel>& cost, std::uint64_t seed,
                                const PlanBudget& budget) const {
  const auto t0 = std::chrono::steady_clock::now();
  const ClockKind clock = budget.clock.value_or(clock_);
  // An ending override is the whole budget: the planner's own run limit gives way to it.
  const StopCondition stop = budget.ending ? budget.extra : tighter(limit_, budget.extra);
  Planner planner(spec_, cost, seed, clock, budget.ending, Deadline::after(t0, budget.deadline_s));
  planner.set_model_rates(rates_);
  planner.run(stop, {}, budget.cancel, budget.stop);
  PlanOutcome out;
  planner.best_path(out.control_points, out.waypoints);
  out.eval = planner.best().eval;
  out.evaluations = planner.evaluations();
  out.generations = planner.generation();
  out.model_s = planner.model_time_s();
  out.status = planner.status();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace evoprog
