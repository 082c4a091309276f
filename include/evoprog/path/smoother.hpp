#pragma once
// The four smoothing curves of paper section III.B ("path smoother and
// fitness"): each turns the N = n + 2 points (start, n control points, goal)
// into m waypoints, the first at the start and the last at the goal.
#include <memory>
#include <string_view>

#include "evoprog/path/path.hpp"

namespace evoprog {

/// Which smoother (genome field Cv, bits 9-10, in code order). Polyline lies
/// outside the genome: the waypoints are the points themselves (m = N), for
/// cost models defined on the waypoints (SPSO, docs/spso.md); a cost model
/// asks for it through CostModel::required_smoother.
enum class SmootherKind : unsigned char { Bezier = 0, BSpline = 1, Rts = 2, TangentCircle = 3, Polyline = 4 };

/// Turns N points into m waypoints. Built for one (N, m); stateless afterwards,
/// so one instance may be shared by threads.
class Smoother {
 public:
  virtual ~Smoother() = default;
  virtual SmootherKind kind() const = 0;
  /// `points` holds N points (first = start, last = goal); `out` is resized to m.
  /// out[0] equals points[0] and out[m-1] equals points[N-1] exactly.
  virtual void smooth(const Path3& points, Path3& out) const = 0;
  int num_points() const { return n_; }
  int num_waypoints() const { return m_; }

 protected:
  Smoother(int n, int m) : n_(n), m_(m) {}
  int n_, m_;
};

/// Builds the smoother of `kind` for `num_points` (>= 2) inputs and `m` (>= 2)
/// outputs (Polyline: m must equal num_points).
std::unique_ptr<Smoother> make_smoother(SmootherKind kind, int num_points, int m);

/// The smoother for (kind, N, m), built once per process and shared: smoothers
/// are immutable, and Bezier and RTS cost O(m·N²) to build. Thread-safe.
std::shared_ptr<const Smoother> shared_smoother(SmootherKind kind, int num_points, int m);

/// Reference time of one smooth() of N = `num_points` points into m
/// waypoints (model time, docs/programmer.md "Time"): Bezier and RTS
/// apply a dense m × N matrix (0.23 ns per entry), the cubic B-spline four
/// basis terms per waypoint (2.3 ns; 3.2 ns until 2026-12-24, before it
/// summed by blocks of waypoints), the tangent-circle curve its arcs
/// (358 ns per call and 17.8 ns per waypoint; 18.6 ns per waypoint until
/// 2026-12-22, afternoon), the polyline nothing. Fitted with the other rates
/// of an evaluation to the wall time of planner runs
/// (scripts/fit-evaluation-rates.py, docs/speed.md "The evaluation's rates
/// fitted to planner runs"; 0.22, 2.5 and 20 ns before, from BM_Smooth).
double reference_smooth_s(SmootherKind kind, int num_points, int m);

/// "bezier", "bspline", "rts", "tangent-circle", "polyline".
std::string_view to_string(SmootherKind k);

}  // namespace evoprog
