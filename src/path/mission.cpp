#include "evoprog/path/mission.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "evoprog/core/error.hpp"
#include "evoprog/core/rng.hpp"

namespace evoprog {

Mission::Mission(std::shared_ptr<const Scenario> s) : scenario_(std::move(s)) {
  init(scenario_->start, scenario_->goal, scenario_->start_z, scenario_->goal_z);
}

Mission::Mission(std::shared_ptr<const Scenario> s, Vec2 start, Vec2 goal) : scenario_(std::move(s)) {
  init(start, goal, std::nullopt, std::nullopt);
}

void Mission::init(Vec2 start, Vec2 goal, std::optional<double> zs, std::optional<double> zg) {
  const Scenario& sc = *scenario_;
  const Terrain& t = *sc.terrain;
  frame_ = Frame::from_start_goal(start, goal);
  start_ = {start.x, start.y, zs ? *zs : t.height(start.x, start.y)};
  goal_ = {goal.x, goal.y, zg ? *zg : t.height(goal.x, goal.y)};
  length_ = std::hypot(goal.x - start.x, goal.y - start.y);
  unit_ = sc.extent() / 150.0;
  // Δd: the paper leaves it open ("a constant distance"); a tenth of the
  // mission length unless the scenario gives it (docs/model.md).
  margin_ = sc.range_margin ? *sc.range_margin : 0.1 * length_;

  // Eqs. `y_min`, `y_max`: the band around ST that holds every threat beside the
  // mission segment (rotated x overlapping [0, |ST|]), widened by Δd.
  double lo = 0, hi = 0;
  auto consider = [&](double xr0, double xr1, double yr0, double yr1) {
    if (xr1 < 0 || xr0 > length_) return;
    lo = std::min(lo, yr0);
    hi = std::max(hi, yr1);
  };
  auto circle = [&](const Site& s) {
    const Vec2 c = frame_.to_rotated(s.center.x, s.center.y);
    consider(c.x - s.radius, c.x + s.radius, c.y - s.radius, c.y + s.radius);
  };
  for (const auto& s : sc.radars) circle(s);
  for (const auto& s : sc.missiles) circle(s);
  for (const auto& r : sc.no_fly_zones) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (Vec2 p : {Vec2{r.x0, r.y0}, Vec2{r.x1, r.y0}, Vec2{r.x0, r.y1}, Vec2{r.x1, r.y1}}) {
      const Vec2 q = frame_.to_rotated(p.x, p.y);
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    }
    consider(x0, x1, y0, y1);
  }
  lo -= margin_;
  hi += margin_;
  // Never wider than the mission space reaches in the rotated frame.
  double blo = 1e300, bhi = -1e300;
  const Rect& b = sc.bounds;
  for (Vec2 p : {Vec2{b.x0, b.y0}, Vec2{b.x1, b.y0}, Vec2{b.x0, b.y1}, Vec2{b.x1, b.y1}}) {
    const double yr = frame_.to_rotated(p.x, p.y).y;
    blo = std::min(blo, yr);
    bhi = std::max(bhi, yr);
  }
  y_min_ = std::max(lo, std::min(blo, 0.0));
  y_max_ = std::min(hi, std::max(bhi, 0.0));
}

std::pair<Vec2, Vec2> random_start_goal(const Scenario& s, std::uint64_t seed) {
  Rng rng(seed);
  const Rect& b = s.bounds;
  const double ext = s.extent(), inset = 0.02 * ext, clear = 0.01 * ext;
  const auto free = [&](Vec2 p) {
    for (const Rect& r : s.no_fly_zones)
      if (p.x > r.x0 - clear && p.x < r.x1 + clear && p.y > r.y0 - clear && p.y < r.y1 + clear) return false;
    return true;
  };
  const auto sample = [&]() {
    return Vec2{rng.uniform(b.x0 + inset, b.x1 - inset), rng.uniform(b.y0 + inset, b.y1 - inset)};
  };
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const Vec2 a = sample(), g = sample();
    if (free(a) && free(g) && std::hypot(g.x - a.x, g.y - a.y) >= 0.3 * ext) return {a, g};
  }
  throw ConfigError(fmt::format("scenario '{}': no room for random missions outside its no-fly zones", s.name));
}

}  // namespace evoprog
