#pragma once
// The paper's cost model (section II.C): objectives f1..f5, constraints g1..g3,
// h1, h2, radar detection with the RCS of the UAV's attitude and the terrain
// mask effect, missile kill probability.
#include <memory>
#include <vector>

#include "evoprog/evaluation/cost_model.hpp"

namespace evoprog {

/// Parameters of the radar model (eqs. `p_radar`, `RCS`); see docs/model.md.
struct RadarModel {
  double zeta1 = 0.5;                 ///< exponent ζ1 (0.5: the sqrt keeps the hot loop free of pow)
  double zeta2 = 2.0;                 ///< scale ζ2
  double a = 1.0, b = 0.5, c = 0.25;  ///< RCS ellipsoid semi-axes (along, across, up), relative
};

/// The lowest height at which a radar sees each point of a raster around it
/// (terrain mask effect): a UAV below it is hidden by the ground.
class RadarMask {
 public:
  RadarMask() = default;
  /// Line of sight from the antenna at `antenna_z` over `terrain` to every raster
  /// cell within `radius` of `center`.
  RadarMask(const Terrain& terrain, Vec2 center, double radius, double antenna_z);
  /// Lowest visible height at (x, y) (nearest raster cell; +inf never, -inf outside).
  double min_visible(double x, double y) const {
    int i = static_cast<int>((x - x0_) * inv_s_ + 0.5);
    int j = static_cast<int>((y - y0_) * inv_s_ + 0.5);
    if (i < 0 || j < 0 || i >= cols_ || j >= rows_) return -1e300;
    return h_[static_cast<long>(j) * cols_ + i];
  }

 private:
  double x0_ = 0, y0_ = 0, inv_s_ = 1;
  int cols_ = 0, rows_ = 0;
  std::vector<double> h_;
};

/// The paper's cost model on one mission.
class PaperCost final : public CostModel {
 public:
  explicit PaperCost(std::shared_ptr<const Mission> mission, RadarModel radar = {});
  std::string_view name() const override { return "paper"; }
  void evaluate(const Path3& control, const Path3& waypoints, Evaluation& out) const override;
  const Mission& mission() const override { return *mission_; }
  /// 6.8 ns per waypoint, plus 0.37 ns per radar or missile site and 0.15 ns
  /// per no-fly zone (fitted to 24 maps: the presets and the paper's maps,
  /// docs/speed.md "The model after the faster evaluation").
  double reference_evaluation_s(int m) const override;
  double reference_work_s(const PathWork& w) const override;
  /// Height of each radar's antenna above the ground (the UAV's safe height).
  double antenna_height() const { return antenna_h_; }
  /// Along-path length of the take-off (landing) phase of a path of `total` length: the
  /// distance to climb (descend) the safe height at half the steepest allowed slope,
  /// at most a tenth of the path (docs/model.md).
  double takeoff_length(double total) const;
  double landing_length(double total) const;

 private:
  std::shared_ptr<const Mission> mission_;
  RadarModel radar_;
  struct RcsTerms {
    double a2 = 0, b2 = 0, c2 = 0, inv_sqrt_k = 0;  ///< squared semi-axes; 1 / sqrt(π a²b²c²)
  } rcs_;
  struct RadarSite {
    double x, y, z, r2, inv_r;
    RadarMask mask;
  };
  struct MissileSite {
    double x, y, z, r2, r4;
  };
  std::vector<RadarSite> radars_;
  std::vector<MissileSite> missiles_;
  std::vector<Rect> nfz_;
  Rect range_bounds_;  // scenario bounds
  double antenna_h_ = 0, roll_scale_ = 1;
};

/// Climb limit α(z) and glide limit β(z) of paper eqs. after `gliding` (z in metres).
inline double climb_limit(double z) { return -1.5377e-10 * z * z - 2.6997e-5 * z + 0.4211; }
inline double glide_limit(double z) { return 2.5063e-9 * z * z - 6.3014e-6 * z - 0.3257; }

}  // namespace evoprog
