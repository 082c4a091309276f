// OMPL's optimising geometric planners behind the PathPlanner interface. The
// choices (state space, validity, objective, budget, seeding, resampling) are
// in docs/peers-ompl-irace.md.
#include "evoprog/peers/ompl_planners.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "evoprog/core/rng.hpp"
#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/problem.hpp"
#include "evoprog/planner/spec.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace evoprog {
namespace {

/// OMPL seeds are 32-bit: the low word of a derived seed.
std::uint_fast32_t seed32(std::uint64_t seed, std::uint64_t tag) {
  return static_cast<std::uint_fast32_t>(derive_seed(seed, {tag}) & 0xFFFFFFFFULL);
}

/// A uniform sampler whose RNG is seeded from the plan seed.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// R^3 whose default samplers (the ones every planner and informed sampler
/// asks for) draw from seeds derived from the plan seed, in creation order.
class SeededSpace final : public ob::RealVectorStateSpace {
 public:
  explicit SeededSpace(std::uint64_t seed) : ob::RealVectorStateSpace(3), seed_(seed) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SeededSampler>(this, seed32(seed_, 0x53414D50ULL + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

/// The planners whose own RNG OMPL 1.5 exposes to subclasses get it seeded too.
template <class P>
class Seeded final : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : P(si) { this->rng_.setLocalSeed(seed); }
};

/// Ground clearance, no-fly zones, mission range: what a state must satisfy.
class Validity final : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const Mission& ms) : ob::StateValidityChecker(si), ms_(ms) {
    tol_ = 1e-9 * std::max(1.0, ms.length());
  }
  bool isValid(const ob::State* s) const override {
    const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
    const Scenario& sc = ms_.scenario();
    if (!sc.bounds.contains(q[0], q[1])) return false;
    const Vec2 r = ms_.frame().to_rotated(q[0], q[1]);
    if (r.x < -tol_ || r.x > ms_.length() + tol_ || r.y < ms_.y_min() - tol_ || r.y > ms_.y_max() + tol_) return false;
    for (const Rect& z : sc.no_fly_zones)
      if (z.contains_open(q[0], q[1])) return false;
    return q[2] - ms_.terrain().height(q[0], q[1]) >= sc.safe_height - tol_;
  }

 private:
  const Mission& ms_;
  double tol_ = 0;
};

/// F as an OMPL cost: w1·length / |SG| for f1, plus the integral along the
/// motion of a threat-and-altitude density that sums to w2·f2 + w3·f3 + w4·f4
/// over a path of about |ST| length with m waypoints (docs/peers-ompl-irace.md).
class FObjective final : public ob::OptimizationObjective {
 public:
  FObjective(const ob::SpaceInformationPtr& si, const Mission& ms, int m) : ob::OptimizationObjective(si), ms_(ms) {
    description_ = "evoprog F (length, altitude, radar, missile)";
    const Scenario& sc = ms.scenario();
    const Weights& w = sc.weights;
    const Vec3 a = ms.start(), b = ms.goal();
    w_len_ = w[0] / std::max(1e-12, std::hypot(b.x - a.x, b.y - a.y, b.z - a.z));
    const double L = std::max(1e-12, ms.length());
    w_alt_ = w[1] / L;
    w_radar_ = w[2] * m / L;
    w_missile_ = w[3] * m / L;
    step_ = ms.unit();
    const Terrain& t = ms.terrain();
    const RadarModel rm{};
    zeta2_ = rm.zeta2;
    // The most visible attitude (head on, beta_z = 1): T = c^2 (eq. `RCS`), terrain mask left out.
    rcs_factor_ = std::sqrt(rm.c) / std::sqrt(std::numbers::pi * rm.a * rm.a * rm.b * rm.b * rm.c * rm.c);
    for (const Site& r : sc.radars)
      radars_.push_back({r.center.x, r.center.y, t.height(r.center.x, r.center.y) + sc.safe_height, r.radius});
    for (const Site& s : sc.missiles)
      missiles_.push_back({s.center.x, s.center.y, t.height(s.center.x, s.center.y), s.radius});
    setCostToGoHeuristic([this](const ob::State* s, const ob::Goal* g) {
      return ob::Cost(w_len_ * g->as<ob::GoalRegion>()->distanceGoal(s));
    });
  }

  /// The density at one state (per unit of path length).
  ob::Cost stateCost(const ob::State* s) const override {
    const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return ob::Cost(density(q[0], q[1], q[2]));
  }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    evaluations_.fetch_add(1, std::memory_order_relaxed);
    const double* p = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* q = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    const double d = std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
    // Trapezoids of at most one map unit: no threat (radius >= 2 units in the paper) is stepped over.
    const int k = std::max(1, static_cast<int>(std::ceil(d / step_)));
    double sum = 0.5 * (density(p[0], p[1], p[2]) + density(q[0], q[1], q[2]));
    for (int i = 1; i < k; ++i) {
      const double t = static_cast<double>(i) / k;
      sum += density(p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2]));
    }
    return ob::Cost(w_len_ * d + sum * d / k);
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(w_len_ * si_->distance(s1, s2));
  }
  long evaluations() const { return evaluations_.load(); }

 private:
  struct Threat {
    double x, y, z, r;
  };
  double density(double x, double y, double z) const {
    double v = w_alt_ * std::max(0.0, z - ms_.terrain().height(x, y));
    for (const Threat& r : radars_) {
      const double d2 = (x - r.x) * (x - r.x) + (y - r.y) * (y - r.y) + (z - r.z) * (z - r.z);
      if (d2 > r.r * r.r) continue;
      v += w_radar_ / (1.0 + zeta2_ * d2 / (r.r * r.r) * rcs_factor_);  // eq. `p_radar`, zeta1 = 0.5
    }
    for (const Threat& s : missiles_) {
      const double d2 = (x - s.x) * (x - s.x) + (y - s.y) * (y - s.y) + (z - s.z) * (z - s.z);
      const double r4 = s.r * s.r * s.r * s.r;
      if (d2 <= s.r * s.r) v += w_missile_ * r4 / (r4 + d2 * d2);  // eq. `missile`
    }
    return v;
  }
  const Mission& ms_;
  double w_len_ = 0, w_alt_ = 0, w_radar_ = 0, w_missile_ = 0, step_ = 1, zeta2_ = 2, rcs_factor_ = 1;
  std::vector<Threat> radars_, missiles_;
  mutable std::atomic<long> evaluations_{0};
};

/// The on-board GA's control points and waypoints for this mission (#CP per 10 map units).
Layout ga_layout(const Mission& ms) {
  PlannerSpec ga;
  ga.control_points = ControlPointRule::Per10;
  return make_layout(ms, control_point_count(ga, ms.length() / ms.unit()));
}

/// The n points at equal arc length strictly inside the polyline `poly`.
void resample(const std::vector<Vec3>& poly, int n, Path3& out, int first) {
  std::vector<double> cum(poly.size(), 0.0);
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const Vec3 a = poly[i - 1], b = poly[i];
    cum[i] = cum[i - 1] + std::hypot(b.x - a.x, b.y - a.y, b.z - a.z);
  }
  const double total = cum.back();
  std::size_t seg = 1;
  for (int k = 1; k <= n; ++k) {
    const double s = total * k / (n + 1);
    while (seg + 1 < poly.size() && cum[seg] < s) ++seg;
    const double len = cum[seg] - cum[seg - 1];
    const double t = len > 0 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
    const Vec3 a = poly[seg - 1], b = poly[seg];
    out.set(static_cast<std::size_t>(first + k - 1),
            {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
  }
}

const char* kind_name(OmplKind k) {
  switch (k) {
    case OmplKind::RrtStar:
      return "ompl-rrtstar";
    case OmplKind::InformedRrtStar:
      return "ompl-informedrrtstar";
    case OmplKind::BitStar:
      return "ompl-bitstar";
    case OmplKind::PrmStar:
      return "ompl-prmstar";
    case OmplKind::Fmt:
      return "ompl-fmt";
  }
  return "ompl";
}

ob::PlannerPtr make_planner(OmplKind k, const ob::SpaceInformationPtr& si, std::uint64_t seed) {
  const std::uint_fast32_t s = seed32(seed, 0x504C4E52ULL);
  switch (k) {
    case OmplKind::RrtStar:
      return std::make_shared<Seeded<og::RRTstar>>(si, s);
    case OmplKind::InformedRrtStar:
      return std::make_shared<Seeded<og::InformedRRTstar>>(si, s);
    case OmplKind::BitStar:
      return std::make_shared<og::BITstar>(si);
    case OmplKind::PrmStar:
      return std::make_shared<Seeded<og::PRMstar>>(si, s);
    case OmplKind::Fmt:
      return std::make_shared<og::FMT>(si);
  }
  return nullptr;
}

}  // namespace

OmplPlanner::OmplPlanner(OmplKind kind) : kind_(kind) {
  // OMPL logs every run at INFO level; the plan result says what happened.
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

std::string OmplPlanner::name() const { return kind_name(kind_); }

PlanOutcome OmplPlanner::plan(const std::shared_ptr<const CostModel>& cost, std::uint64_t seed,
                              const PlanBudget& budget) const {
  const auto t0 = std::chrono::steady_clock::now();
  const Mission& ms = cost->mission();
  const Scenario& sc = ms.scenario();
  const Terrain& terrain = ms.terrain();
  const Layout layout = ga_layout(ms);
  const double H = sc.safe_height;

  // The space: the world box of the mission range (clipped to the mission
  // space) and the genome's height band over the terrain.
  auto space = std::make_shared<SeededSpace>(seed);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (double xr : {0.0, ms.length()})
    for (double yr : {ms.y_min(), ms.y_max()}) {
      const Vec2 p = ms.frame().to_world(xr, yr);
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, std::max(x0, sc.bounds.x0));
  bounds.setHigh(0, std::min(x1, sc.bounds.x1));
  bounds.setLow(1, std::max(y0, sc.bounds.y0));
  bounds.setHigh(1, std::min(y1, sc.bounds.y1));
  bounds.setLow(2, layout.lo[2]);
  bounds.setHigh(2, layout.hi[2]);
  space->setBounds(bounds);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, ms));
  // Motion checks every half terrain cell.
  si->setStateValidityCheckingResolution(std::clamp(0.5 * terrain.spacing() / space->getMaximumExtent(), 1e-4, 0.01));
  si->setup();

  // Start and goal at the safe height over the ground (the path itself takes off and lands).
  const Vec3 S{ms.start().x, ms.start().y, std::max(ms.start().z, terrain.height(ms.start().x, ms.start().y) + H)};
  const Vec3 G{ms.goal().x, ms.goal().y, std::max(ms.goal().z, terrain.height(ms.goal().x, ms.goal().y) + H)};
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = S.x, start[1] = S.y, start[2] = std::min(S.z, layout.hi[2]);
  goal[0] = G.x, goal[1] = G.y, goal[2] = std::min(G.z, layout.hi[2]);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 1e-6 * ms.length());
  auto objective = std::make_shared<FObjective>(si, ms, layout.m);
  pdef->setOptimizationObjective(objective);

  // The budget: the ending override (time, or iterations for generations), the
  // extra limits, and the default time when neither sets a time or iterations.
  double seconds = 0;
  long iterations = 0;
  if (budget.ending) {
    if (budget.ending->kind == EndKind::Time)
      seconds = budget.ending->seconds;
    else
      iterations = budget.ending->generations;
  }
  const StopCondition& ex = budget.extra;
  if (ex.max_seconds > 0) seconds = seconds > 0 ? std::min(seconds, ex.max_seconds) : ex.max_seconds;
  if (ex.max_generations > 0)
    iterations = iterations > 0 ? std::min<long>(iterations, ex.max_generations) : ex.max_generations;
  if (seconds <= 0 && iterations <= 0 && ex.max_evaluations <= 0) seconds = kOmplDefaultSeconds;
  std::atomic<long> checks{0};
  std::atomic<int> why{0};          // 1 time, 2 iterations, 3 evaluations, 4 cancelled, 5 the stop rule
  std::atomic<int> rule_status{0};  // the PlanStatus the stop rule named
  std::mutex rule_mutex;            // OMPL may check from several threads; a caller's test is not thread-safe
  const auto deadline = t0 + std::chrono::duration<double>(seconds);
  ob::PlannerTerminationCondition ptc([&]() {
    const long c = checks.fetch_add(1, std::memory_order_relaxed) + 1;
    int w = 0;
    if (budget.cancel && budget.cancel())
      w = 4;
    else if (ex.max_evaluations > 0 && objective->evaluations() >= ex.max_evaluations)
      w = 3;
    else if (iterations > 0 && c > iterations)
      w = 2;
    else if (seconds > 0 && std::chrono::steady_clock::now() >= deadline)
      w = 1;
    else if (!budget.stop.empty()) {
      // The stop rule sees checks as iterations, the objective's evaluations
      // and the wall time; OMPL keeps no best F to show it (inf, no success).
      RunProgress p;
      p.generation = static_cast<int>(std::min<long>(c, 2147483647L));
      p.evaluations = objective->evaluations();
      p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::lock_guard lock(rule_mutex);
      if (const auto s = budget.stop.check(p)) {
        rule_status.store(static_cast<int>(*s));
        w = 5;
      }
    }
    if (w != 0) {
      int expected = 0;
      why.compare_exchange_strong(expected, w);
    }
    return w != 0;
  });

  ob::PlannerPtr planner = make_planner(kind_, si, seed);
  if (kind_ == OmplKind::Fmt) {
    // FMT* draws all its samples before it plans: as many as it can connect in
    // the time (measured: 1000 samples take about 0.5 s here), 100 to 1000 of them.
    auto& fmt = static_cast<og::FMT&>(*planner);
    fmt.setNumSamples(static_cast<unsigned>(std::clamp(seconds > 0 ? 1000.0 * seconds : 1000.0, 100.0, 1000.0)));
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  planner->solve(ptc);

  // The OMPL path (exact, or approximate toward the goal), else the straight line.
  std::vector<Vec3> poly;
  if (pdef->hasSolution()) {
    const auto& path = static_cast<const og::PathGeometric&>(*pdef->getSolutionPath());
    for (unsigned i = 0; i < static_cast<unsigned>(path.getStateCount()); ++i) {
      const double* q = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
      poly.push_back({q[0], q[1], q[2]});
    }
  }
  if (poly.empty()) poly.push_back({start[0], start[1], start[2]});
  const Vec3 last = poly.back();
  if (last.x != goal[0] || last.y != goal[1] || last.z != goal[2]) poly.push_back({goal[0], goal[1], goal[2]});

  // Control points as the GA has them: start, n points at equal arc length, goal;
  // smoothed by the GA's cubic B-spline, scored with every constraint.
  PlanOutcome out;
  out.control_points.resize(static_cast<std::size_t>(layout.n) + 2);
  out.control_points.set(0, ms.start());
  resample(poly, layout.n, out.control_points, 1);
  out.control_points.set(static_cast<std::size_t>(layout.n) + 1, ms.goal());
  shared_smoother(SmootherKind::BSpline, layout.n + 2, layout.m)->smooth(out.control_points, out.waypoints);
  cost->evaluate(out.control_points, out.waypoints, out.eval);
  out.evaluations = objective->evaluations() + 1;
  out.generations = static_cast<int>(std::min<long>(checks.load(), 2147483647L));
  switch (why.load()) {
    case 2:
      out.status = PlanStatus::Generations;
      break;
    case 3:
      out.status = PlanStatus::Evaluations;
      break;
    case 4:
      out.status = PlanStatus::Cancelled;
      break;
    case 5:
      out.status = static_cast<PlanStatus>(rule_status.load());
      break;
    default:
      out.status = PlanStatus::Time;
      break;
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<NamedPlanner> ompl_planners() {
  const auto entry = [](OmplKind k, const char* what) {
    NamedPlanner p;
    p.name = kind_name(k);
    p.description = what;
    p.peer = std::make_shared<const OmplPlanner>(k);
    return p;
  };
  return {
      entry(OmplKind::RrtStar, "OMPL RRT* (Karaman & Frazzoli 2011), B-spline smoothed"),
      entry(OmplKind::InformedRrtStar, "OMPL Informed RRT* (Gammell et al. 2014), B-spline smoothed"),
      entry(OmplKind::BitStar, "OMPL BIT*, batch informed trees (Gammell et al. 2015), B-spline smoothed"),
      entry(OmplKind::PrmStar, "OMPL PRM* (Karaman & Frazzoli 2011), B-spline smoothed"),
      entry(OmplKind::Fmt, "OMPL FMT*, fast marching tree (Janson et al. 2015), B-spline smoothed"),
  };
}

}  // namespace evoprog
