#pragma once
// The SPSO benchmark's cost model (Phung & Ha, "Safety-enhanced UAV path
// planning with spherical vector-based particle swarm optimization", Applied
// Soft Computing 2021; ../shared/spec/spso-benchmark.md): cost = 5·J1 + J2 +
// 10·J3 + J4 on the waypoints themselves, its infinite terms mapped onto
// Constraints. See docs/spso.md.
#include <memory>

#include "evoprog/evaluation/cost_model.hpp"

namespace evoprog {

/// The SPSO terms of one path (before weighting); J2 with its infinite parts
/// capped at their finite limit (docs/spso.md).
struct SpsoTerms {
  double j1 = 0, j2 = 0, j3 = 0, j4 = 0;
};

/// SPSO's cost on a mission whose scenario has SpsoSettings (make_cost_model
/// builds it for "cost_model": {"kind": "spso"}). Requires the polyline
/// smoother and fixes the free waypoints (the settings' `waypoints`).
class SpsoCost final : public CostModel {
 public:
  /// Throws ConfigError when the mission's scenario has no SPSO settings.
  explicit SpsoCost(std::shared_ptr<const Mission> mission);
  std::string_view name() const override { return "spso"; }
  void evaluate(const Path3& control, const Path3& waypoints, Evaluation& out) const override;
  const Mission& mission() const override { return *mission_; }
  std::optional<SmootherKind> required_smoother() const override { return SmootherKind::Polyline; }
  std::optional<int> fixed_control_points() const override { return settings_.waypoints; }
  std::optional<SearchBox> search_box() const override { return box_; }
  /// 86.5 ns per waypoint (scenario 1, 12 waypoints and 10 control points:
  /// 1.06 µs per evaluation with the decoding; docs/speed.md).
  double reference_evaluation_s(int m) const override { return 86.5e-9 * m; }
  /// The terms of a path of waypoints (world = pixel coordinates, absolute z).
  SpsoTerms terms(const Path3& waypoints) const;
  /// H(x, y): the elevation of the pixel at the rounded (x, y), clamped to the grid.
  double ground(double x, double y) const;
  const SpsoSettings& settings() const { return settings_; }

 private:
  std::shared_ptr<const Mission> mission_;
  SpsoSettings settings_;
  SearchBox box_;
};

}  // namespace evoprog
