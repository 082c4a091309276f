#pragma once
// The planning problem as the operators see it: a genome of control points in
// the rotated frame (paper Fig. "genotype": x, y, z of each control point), its
// search box, and its evaluation through a smoother and a cost model.
#include <memory>
#include <span>
#include <vector>

#include "evoprog/evaluation/cost_model.hpp"
#include "evoprog/path/smoother.hpp"

namespace evoprog {

/// The shape of a genome for one mission: n control points, m waypoints,
/// Δl = |ST| / (n + 1) (section II.B), and the search box of every gene.
struct Layout {
  int n = 0;                   ///< control points between start and goal
  int m = 0;                   ///< waypoints (5 per control point, at least 10)
  double dl = 0;               ///< Δl, the expected spacing of control points along X_R
  double dh = 0;               ///< Δh = Δl / 3 (section III.A)
  std::vector<double> lo, hi;  ///< per gene (3n): x in [(i-1)Δl, (i+1)Δl], y in the widened range, z over the terrain
  int genes() const { return 3 * n; }
};

/// Builds the layout for n control points on a mission; `box` (a cost model's
/// SearchBox) replaces the default y and z ranges.
Layout make_layout(const Mission& mission, int n, const std::optional<SearchBox>& box = std::nullopt);

/// The fixed part of one evaluation's reference time, whatever its size
/// (calls, scratch set-up, the cost model's per-call work): fitted with the
/// other rates of an evaluation to the wall time of planner runs
/// (scripts/fit-evaluation-rates.py; docs/speed.md "The evaluation's rates
/// fitted to planner runs"; 40 ns before, when the calibration's call scale
/// came out 3.8-5.5).
inline constexpr double kEvaluationOverheadS = 268e-9;
/// Decoding one control point, the other part of a call (2 ns before).
inline constexpr double kDecodeSPerControlPoint = 0.12e-9;

/// A mission, a smoother and a cost model bound together: decodes and scores
/// genomes. Read-only after construction, so threads may share it; the scratch
/// buffers live in Workspace.
class Problem {
 public:
  /// `n` and `smoother` are the planner's (#CP rule, Cv); the cost model's
  /// fixed_control_points, required_smoother and search_box override them
  /// (docs/spso.md). With the polyline smoother m = n + 2.
  Problem(std::shared_ptr<const CostModel> cost, int n, SmootherKind smoother);

  const Mission& mission() const { return cost_->mission(); }
  const CostModel& cost() const { return *cost_; }
  const Layout& layout() const { return layout_; }
  const Smoother& smoother() const { return *smoother_; }
  /// Reference time of one evaluate(): a fixed part (kEvaluationOverheadS),
  /// decoding (kDecodeSPerControlPoint), the smoother's reference_smooth_s and
  /// the cost model's reference_evaluation_s.
  /// The model time of one evaluation (docs/programmer.md "Time").
  double reference_evaluation_s() const { return reference_evaluation_s_; }
  /// The part of it that does not grow with the waypoints: kEvaluationOverheadS
  /// and decoding (ModelRates::call_scale prices it).
  double reference_call_s() const { return kEvaluationOverheadS + kDecodeSPerControlPoint * layout_.n; }
  /// Reference time of path-dependent work (CostModel::reference_work_s).
  double reference_work_s(const PathWork& w) const { return cost_->reference_work_s(w); }

  /// Scratch space for one thread.
  struct Workspace {
    Path3 control, waypoints;
    PathWork work;  ///< the sum of the evaluations' Evaluation::work (model time)
  };
  /// Genes (rotated frame) to N = n + 2 world points, start and goal included.
  void control_points(std::span<const double> genes, Path3& out) const;
  /// Decodes, smooths and scores; the waypoints stay in ws.waypoints.
  void evaluate(std::span<const double> genes, Workspace& ws, Evaluation& out) const;
  /// Puts genes back into the representation: x clamped into its cell and
  /// sorted (monotone along X_R, section II.B), y and z clamped into the box.
  void canonicalize(std::span<double> genes) const;

 private:
  std::shared_ptr<const CostModel> cost_;
  Layout layout_;
  std::shared_ptr<const Smoother> smoother_;
  double reference_evaluation_s_ = 0;
};

}  // namespace evoprog
