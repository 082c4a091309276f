#pragma once
// When a planner run ends: its limits (StopCondition, plain numbers that
// checkpoints and planner files keep), the rules that compose them (StopRule:
// any-of, all-of, a caller's test) and why it ended (PlanStatus).
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace evoprog {

/// Extra limits on a run, on top of the spec's own ending criterion; 0 = none.
/// The first limit reached ends the run (StopRule::from gives it as a rule).
struct StopCondition {
  int max_generations = 0;
  long max_evaluations = 0;
  double max_seconds = 0;
  /// max_seconds holds: a generation is not started when the mean generation
  /// so far says it would end past it (EP's run limit 5·E_t, run_limit();
  /// docs/programmer.md "The run limit"). Otherwise the run ends at the first
  /// generation boundary past it, as a running-time ending criterion.
  bool seconds_hold = false;
};

/// Why a planner run ended (Planner::status, PlanOutcome::status).
enum class PlanStatus {
  Running = 0,  ///< not ended yet
  Generations,  ///< the generation limit (the spec's End = generations, or a budget's)
  Time,         ///< the time limit (the spec's End = running time, or a budget's) under the run's clock
  Evaluations,  ///< the evaluation budget
  Premature,    ///< every population stopped early (Case1 with Case3 = 0, or Case2 = kill)
  Deadline,     ///< the hard wall-clock deadline of PlanBudget::deadline_s
  Cancelled,    ///< the caller's cancel test returned true
  Target,       ///< a StopRule's target held: fitness at most a value, or a successful path
  Stopped,      ///< a StopRule's caller test (StopRule::when) returned true
};
/// "generations", "time", "evaluations", "premature", "deadline", "cancelled",
/// "target", "stopped" ("" while running).
const char* to_string(PlanStatus s);

/// What a stop rule sees, after each generation of a genome planner (after
/// each evaluation of a pagmo2 peer, at each termination check of an OMPL one).
struct RunProgress {
  int generation = 0;                                             ///< generations (iterations for peers) completed
  long evaluations = 0;                                           ///< cost-model evaluations so far
  double seconds = 0;                                             ///< time so far under the run's clock
  double best_fitness = std::numeric_limits<double>::infinity();  ///< the best path's F (inf: unknown)
  bool best_success = false;                                      ///< the best path so far is a success
};

/// A stop test that composes. Leaves: a generation, evaluation or time limit,
/// a target (F at most a value, or a successful path) and a caller's test;
/// any_of / all_of (also `||`, `&&`) combine rules. An empty rule never holds.
/// Rules are immutable and cheap to copy (shared nodes). A rule is run-time
/// only: planner files and checkpoints keep StopCondition limits, not rules.
class StopRule {
 public:
  StopRule() = default;
  static StopRule generations(int n);         ///< Generations once generation >= n
  static StopRule evaluations(long n);        ///< Evaluations once evaluations >= n
  static StopRule seconds(double s);          ///< Time once seconds >= s (the run's clock)
  static StopRule fitness_at_most(double f);  ///< Target once the best F <= f
  static StopRule success();                  ///< Target once the best path is a success
  /// Stopped once `test` returns true (a caller's test: a GUI button, a
  /// convergence rule of one's own, a Python callable).
  static StopRule when(std::function<bool(const RunProgress&)> test);
  /// Holds when one of `rules` holds; the first that holds names the status.
  static StopRule any_of(std::vector<StopRule> rules);
  /// Holds when every one of `rules` holds; the last of them names the status.
  static StopRule all_of(std::vector<StopRule> rules);
  /// The limits of `c` that are set, as any_of (empty when none is set).
  static StopRule from(const StopCondition& c);

  /// Why the rule holds for `p`, or nothing when it does not.
  std::optional<PlanStatus> check(const RunProgress& p) const;
  bool empty() const { return node_ == nullptr; }

 private:
  struct Node;
  explicit StopRule(std::shared_ptr<const Node> n) : node_(std::move(n)) {}
  std::shared_ptr<const Node> node_;
};

/// any_of({a, b}) and all_of({a, b}); an empty side gives the other side.
StopRule operator||(const StopRule& a, const StopRule& b);
StopRule operator&&(const StopRule& a, const StopRule& b);

}  // namespace evoprog
