// Rpar: repair toward feasibility after exploitation and exploration (Choi &
// Oh 2003 style: greedy search on the violating genes; plus random and
// heuristic variants; docs/operators-other.md). Each trial is evaluated and
// kept only when the run's sort says it is better.
#include <algorithm>
#include <cmath>
#include <limits>

#include "other_operators.hpp"

namespace evoprog::detail {
namespace {

/// Signed move along Y_R that takes rotated point (x, y) out of `r` (with a margin).
double nfz_exit(const Frame& f, const Rect& r, double x, double y, double margin) {
  const Vec2 p = f.to_world(x, y);
  const double dx = -f.sin_t, dy = f.cos_t;  // world direction of +Y_R
  double tmin = -std::numeric_limits<double>::infinity(), tmax = std::numeric_limits<double>::infinity();
  auto slab = [&](double p0, double d, double a, double b) {
    if (std::abs(d) < 1e-12) return;
    const double t1 = (a - p0) / d, t2 = (b - p0) / d;
    tmin = std::max(tmin, std::min(t1, t2));
    tmax = std::min(tmax, std::max(t1, t2));
  };
  slab(p.x, dx, r.x0, r.x1);
  slab(p.y, dy, r.y0, r.y1);
  if (!std::isfinite(tmin) || !std::isfinite(tmax)) return 0;
  return -tmin < tmax ? tmin - margin : tmax + margin;
}

const Rect* inside_zone(const Scenario& sc, const Frame& f, double x, double y) {
  const Vec2 w = f.to_world(x, y);
  for (const Rect& r : sc.no_fly_zones)
    if (r.contains_open(w.x, w.y)) return &r;
  return nullptr;
}

/// Moves control point i toward feasibility by at most cap_y across and cap_z up.
void move_point(const Problem& problem, std::vector<double>& g, int i, double cap_y, double cap_z) {
  const Mission& ms = problem.mission();
  const Scenario& sc = ms.scenario();
  const Frame& f = ms.frame();
  const Layout& L = problem.layout();
  double& y = g[3 * i + 1];
  double& z = g[3 * i + 2];
  const double x = g[3 * i];
  double dy = 0;
  if (y < ms.y_min() || y > ms.y_max()) {
    dy = std::clamp(y, ms.y_min(), ms.y_max()) - y;
  } else if (const Rect* r = inside_zone(sc, f, x, y)) {
    dy = nfz_exit(f, *r, x, y, 0.05 * L.dl);
  }
  y += std::clamp(dy, -cap_y, cap_y);
  const Vec2 w = f.to_world(x, y);
  const double need = ms.terrain().height(w.x, w.y) + 1.05 * sc.safe_height - z;
  if (need > 0) z += std::min(need, cap_z);
}

}  // namespace

void violating_points(const Problem& problem, std::span<const double> g, std::vector<int>& out) {
  out.clear();
  const Mission& ms = problem.mission();
  const Scenario& sc = ms.scenario();
  const Frame& f = ms.frame();
  const int n = problem.layout().n;
  for (int i = 0; i < n; ++i) {
    const double x = g[3 * i], y = g[3 * i + 1], z = g[3 * i + 2];
    const Vec2 w = f.to_world(x, y);
    const bool low = z < ms.terrain().height(w.x, w.y) + sc.safe_height;
    const bool out_of_range = y < ms.y_min() || y > ms.y_max();
    if (low || out_of_range || inside_zone(sc, f, x, y)) out.push_back(i);
  }
}

void Repairer::repair(Individual& ind, const Problem& problem, Rng& rng, const Evaluator& eval, const Better& better) {
  if (kind_ == RepairKind::None || ind.eval.g.total() <= 0) return;
  const Layout& L = problem.layout();
  violating_points(problem, ind.genes, violating_);
  work_.genes += L.genes();  // the scan
  if (violating_.empty()) return;
  const auto v = static_cast<double>(violating_.size());
  const Mission& ms = problem.mission();
  // A repaired candidate replaces the individual only when the sort says it is better.
  const auto keep_if_better = [&](Individual& cand) {
    if (better(cand.eval, ind.eval)) {
      ind.genes.swap(cand.genes);
      ind.eval = cand.eval;
    }
  };
  switch (kind_) {
    case RepairKind::None:
      return;
    case RepairKind::Greedy:
      // One small step per violating point (Δl/2 across, Δh/2 up), each kept when better.
      work_.genes += v * L.genes(), work_.moves += v;
      for (int i : violating_) {
        trial_.genes = ind.genes;
        move_point(problem, trial_.genes, i, 0.5 * L.dl, 0.5 * L.dh);
        problem.canonicalize(trial_.genes);
        eval(trial_);
        keep_if_better(trial_);
      }
      return;
    case RepairKind::Random: {
      // kRandomTries re-draws of the violating points' y (mission range) and z
      // (terrain + safe height .. + 2Δh); the best try is kept when better.
      bool have = false;
      const Frame& f = ms.frame();
      work_.genes += kRandomTries * L.genes(), work_.moves += kRandomTries * v;
      for (int t = 0; t < kRandomTries; ++t) {
        trial_.genes = ind.genes;
        for (int i : violating_) {
          const double y = rng.uniform(ms.y_min(), ms.y_max());
          const Vec2 w = f.to_world(trial_.genes[3 * i], y);
          const double base = ms.terrain().height(w.x, w.y) + ms.scenario().safe_height;
          trial_.genes[3 * i + 1] = y;
          trial_.genes[3 * i + 2] = rng.uniform(base, base + 2.0 * L.dh);
        }
        problem.canonicalize(trial_.genes);
        eval(trial_);
        if (!have || better(trial_.eval, best_.eval)) {
          best_.genes.swap(trial_.genes);
          best_.eval = trial_.eval;
          have = true;
        }
      }
      if (have) keep_if_better(best_);
      return;
    }
    case RepairKind::Heuristic: {
      // Every violating point moved all the way: out of no-fly zones along Y_R
      // (three passes for neighbouring zones), into the mission range, above
      // terrain + safe height; one evaluation.
      trial_.genes = ind.genes;
      const double inf = std::numeric_limits<double>::infinity();
      work_.genes += L.genes(), work_.moves += 3 * v;
      for (int pass = 0; pass < 3; ++pass)
        for (int i : violating_) move_point(problem, trial_.genes, i, inf, inf);
      problem.canonicalize(trial_.genes);
      eval(trial_);
      keep_if_better(trial_);
      return;
    }
  }
}

}  // namespace evoprog::detail
