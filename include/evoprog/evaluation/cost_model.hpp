#pragma once
// The evaluator interface: every planner (ours, pagmo's, OMPL's) is scored
// through a CostModel, so that cost models can be swapped per scenario.
#include <memory>
#include <optional>
#include <string_view>

#include "evoprog/evaluation/evaluation.hpp"
#include "evoprog/path/mission.hpp"
#include "evoprog/path/path.hpp"
#include "evoprog/path/smoother.hpp"

namespace evoprog {

/// A cost model's own search box for control points: y in the rotated frame
/// (the widened mission range of make_layout otherwise) and absolute z.
struct SearchBox {
  double y_lo = 0, y_hi = 0, z_lo = 0, z_hi = 0;
};

/// Scores a path on a mission. Immutable after construction: safe to share
/// between threads.
class CostModel {
 public:
  virtual ~CostModel() = default;
  virtual std::string_view name() const = 0;
  /// `control` holds the N = n + 2 points in world coordinates (start, control
  /// points, goal), `waypoints` the m smoothed points (first = start, last = goal).
  virtual void evaluate(const Path3& control, const Path3& waypoints, Evaluation& out) const = 0;
  virtual const Mission& mission() const = 0;
  /// The smoother the model is defined on, overriding the planner's Cv (SPSO:
  /// polyline); nullopt = the planner's own. Honoured by Problem.
  virtual std::optional<SmootherKind> required_smoother() const { return std::nullopt; }
  /// The number of free control points the problem fixes, overriding the
  /// planner's #CP rule (SPSO: 10); nullopt = the rule's. Honoured by Problem.
  virtual std::optional<int> fixed_control_points() const { return std::nullopt; }
  /// The model's search box, overriding make_layout's y and z ranges; nullopt = the default box.
  virtual std::optional<SearchBox> search_box() const { return std::nullopt; }
  /// Reference time of one evaluate() of m waypoints: the model time an
  /// evaluation adds (docs/programmer.md "Time"), what the model's own
  /// work costs on the reference machine; the smoother's is added by Problem.
  /// A model that does not say counts as the paper's on a map without threats.
  virtual double reference_evaluation_s(int m) const { return 4.23e-9 * m; }
  /// Reference time of the path-dependent work that evaluations reported in
  /// Evaluation::work (summed over a run); 0 for a model whose cost does not
  /// depend on where the path flies.
  virtual double reference_work_s(const PathWork&) const { return 0; }
};

/// The cost model a mission's scenario asks for (the paper's model, section
/// II.C, unless the scenario names another): the one place that chooses it.
std::shared_ptr<const CostModel> make_cost_model(std::shared_ptr<const Mission> mission);

}  // namespace evoprog
