#include "evoprog/search/problem.hpp"

#include <algorithm>
#include <cmath>

namespace evoprog {

Layout make_layout(const Mission& mission, int n, const std::optional<SearchBox>& box) {
  Layout L;
  L.n = std::max(1, n);
  L.m = std::max(10, 5 * L.n);
  L.dl = mission.length() / (L.n + 1);
  L.dh = L.dl / 3.0;
  const Terrain& t = mission.terrain();
  const double H = mission.scenario().safe_height;
  // y: the mission range widened by Δl on each side, so that h2 can be violated
  // and repaired; z: from the lowest ground to well above the highest.
  const double ylo = box ? box->y_lo : mission.y_min() - L.dl, yhi = box ? box->y_hi : mission.y_max() + L.dl;
  const double zlo = box ? box->z_lo : t.min_height();
  const double zhi = box ? box->z_hi : t.max_height() + std::max(4.0 * H, 0.25 * (t.max_height() - t.min_height()) + H);
  L.lo.resize(3 * L.n);
  L.hi.resize(3 * L.n);
  for (int i = 0; i < L.n; ++i) {
    L.lo[3 * i] = std::max(0.0, i * L.dl);
    L.hi[3 * i] = std::min(mission.length(), (i + 2) * L.dl);
    L.lo[3 * i + 1] = ylo;
    L.hi[3 * i + 1] = yhi;
    L.lo[3 * i + 2] = zlo;
    L.hi[3 * i + 2] = zhi;
  }
  return L;
}

Problem::Problem(std::shared_ptr<const CostModel> cost, int n, SmootherKind smoother)
    : cost_(std::move(cost)),
      layout_(make_layout(cost_->mission(), cost_->fixed_control_points().value_or(n), cost_->search_box())) {
  const SmootherKind kind = cost_->required_smoother().value_or(smoother);
  if (kind == SmootherKind::Polyline) layout_.m = layout_.n + 2;
  smoother_ = shared_smoother(kind, layout_.n + 2, layout_.m);
  reference_evaluation_s_ = reference_call_s() + reference_smooth_s(kind, layout_.n + 2, layout_.m) +
                            cost_->reference_evaluation_s(layout_.m);
}

void Problem::control_points(std::span<const double> g, Path3& out) const {
  const Mission& ms = mission();
  const int n = layout_.n;
  out.resize(n + 2);
  out.set(0, ms.start());
  const Frame& f = ms.frame();
  for (int i = 0; i < n; ++i) {
    const Vec2 p = f.to_world(g[3 * i], g[3 * i + 1]);
    out.x[i + 1] = p.x;
    out.y[i + 1] = p.y;
    out.z[i + 1] = g[3 * i + 2];
  }
  out.set(n + 1, ms.goal());
}

void Problem::evaluate(std::span<const double> genes, Workspace& ws, Evaluation& out) const {
  control_points(genes, ws.control);
  smoother_->smooth(ws.control, ws.waypoints);
  cost_->evaluate(ws.control, ws.waypoints, out);
  ws.work += out.work;
}

void Problem::canonicalize(std::span<double> g) const {
  const int n = layout_.n;
  for (int k = 0; k < 3 * n; ++k) {
    double v = g[k];
    if (!std::isfinite(v)) v = 0.5 * (layout_.lo[k] + layout_.hi[k]);
    g[k] = std::clamp(v, layout_.lo[k], layout_.hi[k]);
  }
  // Monotone along X_R: insertion sort of the x coordinates (n is small and
  // the genes are nearly sorted already).
  for (int i = 1; i < n; ++i) {
    const double x = g[3 * i];
    int j = i - 1;
    while (j >= 0 && g[3 * j] > x) {
      g[3 * (j + 1)] = g[3 * j];
      --j;
    }
    g[3 * (j + 1)] = x;
  }
}

}  // namespace evoprog
