#include "evoprog/planner/stop.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "evoprog/core/error.hpp"

namespace evoprog {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Running:
      return "";
    case PlanStatus::Generations:
      return "generations";
    case PlanStatus::Time:
      return "time";
    case PlanStatus::Evaluations:
      return "evaluations";
    case PlanStatus::Premature:
      return "premature";
    case PlanStatus::Deadline:
      return "deadline";
    case PlanStatus::Cancelled:
      return "cancelled";
    case PlanStatus::Target:
      return "target";
    case PlanStatus::Stopped:
      return "stopped";
  }
  return "";
}

struct StopRule::Node {
  enum class Kind { Generations, Evaluations, Seconds, Fitness, Success, When, AnyOf, AllOf } kind;
  double limit = 0;
  std::function<bool(const RunProgress&)> test;
  std::vector<StopRule> children;
};

namespace {
void check_limit(const char* what, double v) {
  if (!(v > 0) || !std::isfinite(v)) throw ConfigError(fmt::format("stop rule: {} must be above 0 (got {})", what, v));
}
}  // namespace

StopRule StopRule::generations(int n) {
  check_limit("generations", n);
  return StopRule(std::make_shared<const Node>(Node{Node::Kind::Generations, static_cast<double>(n), {}, {}}));
}
StopRule StopRule::evaluations(long n) {
  check_limit("evaluations", static_cast<double>(n));
  return StopRule(std::make_shared<const Node>(Node{Node::Kind::Evaluations, static_cast<double>(n), {}, {}}));
}
StopRule StopRule::seconds(double s) {
  check_limit("seconds", s);
  return StopRule(std::make_shared<const Node>(Node{Node::Kind::Seconds, s, {}, {}}));
}
StopRule StopRule::fitness_at_most(double f) {
  if (std::isnan(f)) throw ConfigError("stop rule: the target fitness is NaN");
  return StopRule(std::make_shared<const Node>(Node{Node::Kind::Fitness, f, {}, {}}));
}
StopRule StopRule::success() { return StopRule(std::make_shared<const Node>(Node{Node::Kind::Success, 0, {}, {}})); }
StopRule StopRule::when(std::function<bool(const RunProgress&)> test) {
  if (!test) throw ConfigError("stop rule: when() needs a test");
  return StopRule(std::make_shared<const Node>(Node{Node::Kind::When, 0, std::move(test), {}}));
}

namespace {
// The non-empty rules of `rules`.
std::vector<StopRule> non_empty(std::vector<StopRule> rules) {
  std::erase_if(rules, [](const StopRule& r) { return r.empty(); });
  return rules;
}
}  // namespace

StopRule StopRule::any_of(std::vector<StopRule> rules) {
  rules = non_empty(std::move(rules));
  if (rules.empty()) return {};
  if (rules.size() == 1) return rules.front();
  return StopRule(std::make_shared<const Node>(Node{Node::Kind::AnyOf, 0, {}, std::move(rules)}));
}
StopRule StopRule::all_of(std::vector<StopRule> rules) {
  rules = non_empty(std::move(rules));
  if (rules.empty()) return {};
  if (rules.size() == 1) return rules.front();
  return StopRule(std::make_shared<const Node>(Node{Node::Kind::AllOf, 0, {}, std::move(rules)}));
}
StopRule StopRule::from(const StopCondition& c) {
  std::vector<StopRule> v;
  if (c.max_generations > 0) v.push_back(generations(c.max_generations));
  if (c.max_evaluations > 0) v.push_back(evaluations(c.max_evaluations));
  if (c.max_seconds > 0) v.push_back(seconds(c.max_seconds));
  return any_of(std::move(v));
}

std::optional<PlanStatus> StopRule::check(const RunProgress& p) const {
  if (!node_) return std::nullopt;
  const Node& n = *node_;
  switch (n.kind) {
    case Node::Kind::Generations:
      return p.generation >= n.limit ? std::optional(PlanStatus::Generations) : std::nullopt;
    case Node::Kind::Evaluations:
      return static_cast<double>(p.evaluations) >= n.limit ? std::optional(PlanStatus::Evaluations) : std::nullopt;
    case Node::Kind::Seconds:
      return p.seconds >= n.limit ? std::optional(PlanStatus::Time) : std::nullopt;
    case Node::Kind::Fitness:
      return p.best_fitness <= n.limit ? std::optional(PlanStatus::Target) : std::nullopt;
    case Node::Kind::Success:
      return p.best_success ? std::optional(PlanStatus::Target) : std::nullopt;
    case Node::Kind::When:
      return n.test(p) ? std::optional(PlanStatus::Stopped) : std::nullopt;
    case Node::Kind::AnyOf:
      for (const StopRule& r : n.children)
        if (auto s = r.check(p)) return s;
      return std::nullopt;
    case Node::Kind::AllOf: {
      std::optional<PlanStatus> last;
      for (const StopRule& r : n.children) {
        last = r.check(p);
        if (!last) return std::nullopt;
      }
      return last;
    }
  }
  return std::nullopt;
}

StopRule operator||(const StopRule& a, const StopRule& b) { return StopRule::any_of({a, b}); }
StopRule operator&&(const StopRule& a, const StopRule& b) { return StopRule::all_of({a, b}); }

}  // namespace evoprog
