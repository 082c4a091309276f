#pragma once
// One interface for every path planner: the genome planners of the operator
// library (a PlannerSpec run by the engine) and the peers (pagmo2, OMPL), so
// that the CLI, the bench suites and the Python bindings run any of them the
// same way, under the same budget, timed the same way.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/planner/engine.hpp"
#include "evoprog/search/spec.hpp"

namespace evoprog {

/// The budget of one planner run, beyond the planner's own ending criterion.
struct PlanBudget {
  /// Limits on top of the planner's own ending (and its run limit): the first reached ends the run.
  StopCondition extra{};
  /// A composable rule on top of `extra` (any-of, all-of, targets, a
  /// caller's test; planner/stop.hpp): the run ends when it holds, with the
  /// status it names. Empty = none.
  StopRule stop{};
  /// Replaces the planner's own ending criterion and run limit (equal budgets:
  /// the same generations, or the same running time, for every planner).
  std::optional<EndingOverride> ending{};
  /// The clock of the run's time limits; unset = the planner's own.
  std::optional<ClockKind> clock{};
  /// Polled between generations (iterations for peers): true ends the run as Cancelled.
  std::function<bool()> cancel{};
  /// A hard wall-clock deadline in seconds from the call to plan() (0 = none):
  /// the run stops at it, even inside a generation, and returns its best path
  /// so far with status Deadline. It is the one bound on a planner that has
  /// no run limit of its own (a `--genome`: 10 populations of 600 can run for
  /// minutes). A genome planner reads the clock every Deadline::kPollEvery
  /// evaluations and between operators; a peer through `cancel` (plan() of
  /// api/plan.hpp wraps it). docs/speed.md.
  double deadline_s = 0;
};

/// What one planner run returned, and what it cost.
struct PlanOutcome {
  Path3 control_points;  ///< world coordinates, start and goal included
  Path3 waypoints;       ///< world coordinates, first = start, last = goal
  Evaluation eval;       ///< the returned path, scored by the run's cost model
  long evaluations = 0;  ///< cost-model evaluations used
  int generations = 0;   ///< generations (iterations for peers)
  double wall_s = 0;     ///< wall time of the whole run, construction included
  double model_s = 0;    ///< model time of its work (0 when the planner has no model clock)
  PlanStatus status = PlanStatus::Generations;
};

/// Any path planner. Implementations are immutable and may be shared between threads.
class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  /// The registry name ("ga", "pagmo-de", "ompl-rrtstar", ...).
  virtual std::string name() const = 0;
  /// Plans the mission of `cost` with `seed`: the same seed and budget give the
  /// same path whenever the budget does not depend on the wall clock.
  virtual PlanOutcome plan(const std::shared_ptr<const CostModel>& cost, std::uint64_t seed,
                           const PlanBudget& budget) const = 0;
};

/// A planner of the operator library: the engine running a PlannerSpec, under
/// its own run limit and clock (an evolved planner keeps those it was evolved
/// with, docs/programmer.md).
class GenomePlanner final : public PathPlanner {
 public:
  GenomePlanner(std::string name, const PlannerSpec& spec, const StopCondition& limit = {},
                ClockKind clock = ClockKind::Wall, const ModelRates& rates = {});
  std::string name() const override { return name_; }
  PlanOutcome plan(const std::shared_ptr<const CostModel>& cost, std::uint64_t seed,
                   const PlanBudget& budget) const override;
  const PlannerSpec& spec() const { return spec_; }
  const StopCondition& limit() const { return limit_; }
  ClockKind clock() const { return clock_; }
  /// The rates of its model clock (an evolved planner's calibration).
  const ModelRates& rates() const { return rates_; }

 private:
  std::string name_;
  PlannerSpec spec_;
  StopCondition limit_;
  ClockKind clock_;
  ModelRates rates_;
};

/// The tighter of two stop conditions, field by field (0 = none).
StopCondition tighter(const StopCondition& a, const StopCondition& b);

}  // namespace evoprog
