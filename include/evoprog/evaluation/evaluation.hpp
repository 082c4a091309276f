#pragma once
// The result of evaluating one path: the five objectives f1..f5 and their
// weighted sum F (paper section II.C, eq. `muti-object`), the five constraints
// and the paper's success rule.
#include <array>

namespace evoprog {

/// f1..f5: length, altitude, radar, missile, turning (eqs. `length`,
/// `flight_altitude`, `radar`, `f_missile`, `turning_angle`).
struct Objectives {
  double length = 0, altitude = 0, radar = 0, missile = 0, turning = 0;
  std::array<double, 5> as_array() const { return {length, altitude, radar, missile, turning}; }
};

/// Constraint violations, each >= 0 (0 = satisfied): g1 climb, g2 glide, g3
/// minimum height (eqs. `climbing`, `gliding`, g3), h1 waypoints inside a no-fly
/// zone (eq. `NFZ`), h2 control points out of the mission range (eq. `mission_range`).
struct Constraints {
  /// A constraint counts as violated when its value exceeds this (rounding
  /// noise of a path on the boundary is not a violation).
  static constexpr double kTolerance = 1e-12;
  static bool is_violated(double v) { return v > kTolerance; }

  double climb = 0, glide = 0, min_height = 0, no_fly = 0, range = 0;
  std::array<double, 5> as_array() const { return {climb, glide, min_height, no_fly, range}; }
  /// Number of violated constraints.
  int violated() const;
  /// Sum of the violations.
  double total() const { return climb + glide + min_height + no_fly + range; }
};

/// Work of an evaluation that depends on where the path flies, which model
/// time counts beyond the per-waypoint cost (CostModel::reference_work_s;
/// docs/programmer.md "Time"). The paper's model: the waypoint-threat pairs
/// it tested (the waypoints of the chunks whose box meets a radar's or
/// missile site's sphere or a no-fly zone), and the radar terms it computed
/// (the waypoint in range and visible from the antenna).
struct PathWork {
  long threat_pairs = 0, radar_terms = 0;
  PathWork& operator+=(const PathWork& o) {
    threat_pairs += o.threat_pairs, radar_terms += o.radar_terms;
    return *this;
  }
};

/// Everything known about one path after evaluation.
struct Evaluation {
  Objectives f;
  double fitness = 0;  ///< F = sum w_i f_i
  Constraints g;
  int no_fly_segments = 0;  ///< segments between waypoints that cross a no-fly zone
  bool success = false;     ///< the paper's rule, see `is_success`
  PathWork work;            ///< what this evaluation cost beyond its waypoints (model time)
};

/// Paper section V.B: at most one constraint violated, and by at most 0.1.
bool is_success(const Constraints& g);

/// The strict rule of the suites (docs/bench.md): a success whose path also
/// crosses no no-fly zone with a segment (the paper's h1 sees waypoints only).
inline bool is_strict_success(const Evaluation& e) { return e.success && e.no_fly_segments == 0; }

/// The user-facing order of paths: a success beats a failure; among
/// successes the lower fitness wins; among failures the smaller total
/// violation, then the lower fitness. (Defined with the engine that uses it
/// most, src/planner/engine.cpp; the operators use it too.)
bool better_path(const Evaluation& a, const Evaluation& b);

}  // namespace evoprog
