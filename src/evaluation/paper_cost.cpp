// The paper's cost model (section II.C). Every choice the paper leaves open is
// listed in docs/model.md with its reason.
#include "evoprog/evaluation/paper_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "../core/vector_clones.hpp"

namespace evoprog {
namespace {

/// Does segment p-q pass through the open interior of r (slab clipping, as the checker)?
inline bool segment_hits(double px, double py, double qx, double qy, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double d[2] = {qx - px, qy - py}, o[2] = {px, py}, lo[2] = {r.x0, r.y0}, hi[2] = {r.x1, r.y1};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (!(lo[k] < o[k] && o[k] < hi[k])) return false;
    } else {
      double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 >= t1) return false;
    }
  }
  return true;
}

}  // namespace

RadarMask::RadarMask(const Terrain& terrain, Vec2 center, double radius, double antenna_z) {
  // A raster of at most 97 x 97 cells over the radar's square, no finer than the terrain.
  const double s = std::max(terrain.spacing(), 2.0 * radius / 96.0);
  inv_s_ = 1.0 / s;
  cols_ = rows_ = 2 * static_cast<int>(std::ceil(radius / s)) + 1;
  x0_ = center.x - (cols_ / 2) * s;
  y0_ = center.y - (rows_ / 2) * s;
  h_.assign(static_cast<std::size_t>(cols_) * rows_, 0.0);
  const double step = std::max(0.5 * terrain.spacing(), 0.5 * s);
  for (int j = 0; j < rows_; ++j)
    for (int i = 0; i < cols_; ++i) {
      const double px = x0_ + i * s, py = y0_ + j * s;
      // The UAV at height z over P is seen when the sight line from the antenna
      // clears the ground at every fraction t of the way: z >= zs + (g(Q_t) - zs) / t.
      double need = terrain.height(px, py);
      const double dist = std::hypot(px - center.x, py - center.y);
      const int k_max = static_cast<int>(dist / step);
      for (int k = 1; k < k_max; ++k) {
        const double t = k * step / dist;
        const double g = terrain.height(center.x + t * (px - center.x), center.y + t * (py - center.y));
        need = std::max(need, antenna_z + (g - antenna_z) / t);
      }
      h_[static_cast<std::size_t>(j) * cols_ + i] = need;
    }
}

PaperCost::PaperCost(std::shared_ptr<const Mission> mission, RadarModel radar)
    : mission_(std::move(mission)), radar_(radar) {
  rcs_.a2 = radar_.a * radar_.a, rcs_.b2 = radar_.b * radar_.b, rcs_.c2 = radar_.c * radar_.c;
  rcs_.inv_sqrt_k = 1.0 / std::sqrt(std::numbers::pi * rcs_.a2 * rcs_.b2 * rcs_.c2);
  const Scenario& sc = mission_->scenario();
  const Terrain& t = mission_->terrain();
  // The antenna stands on a mast as tall as the UAV's safe height (docs/model.md).
  antenna_h_ = sc.safe_height;
  // Roll of a coordinated turn: a turn of radius |ST|/15 banks 45° (docs/model.md).
  roll_scale_ = mission_->length() / 15.0;
  for (const auto& r : sc.radars) {
    const double z = t.height(r.center.x, r.center.y) + antenna_h_;
    radars_.push_back(
        {r.center.x, r.center.y, z, r.radius * r.radius, 1.0 / r.radius, RadarMask(t, r.center, r.radius, z)});
  }
  for (const auto& m : sc.missiles) {
    const double r2 = m.radius * m.radius;
    missiles_.push_back({m.center.x, m.center.y, t.height(m.center.x, m.center.y), r2, r2 * r2});
  }
  nfz_ = sc.no_fly_zones;
  range_bounds_ = sc.bounds;
}

double PaperCost::takeoff_length(double total) const {
  const double h = mission_->scenario().safe_height;
  return std::min(h / (0.5 * climb_limit(mission_->start().z)), 0.1 * total);
}

double PaperCost::landing_length(double total) const {
  const double h = mission_->scenario().safe_height;
  return std::min(h / (0.5 * std::abs(glide_limit(mission_->goal().z))), 0.1 * total);
}

namespace {

/// Segment k: 3-D length, and slope minus the climb limit and glide limit
/// minus slope at the segment's starting height.
inline void segment_terms(double dx, double dy, double dz, double z, double tiny, double& seg, double& cv, double& gv) {
  const double h2 = dx * dx + dy * dy;
  seg = std::sqrt(h2 + dz * dz);
  const double hh = std::sqrt(h2);
  const double slope = dz / (hh > tiny ? hh : tiny);
  cv = slope - (-1.5377e-10 * z * z - 2.6997e-5 * z + 0.4211);
  gv = (2.5063e-9 * z * z - 6.3014e-6 * z - 0.3257) - slope;
}

/// The turning angle at a waypoint between the heading a (the segment into
/// it) and the direction to the goal b (eq. `turning_angle`), as
/// atan2(|a × b|, a · b): no square root, one division; 0 where either is
/// degenerate.
inline double turning_angle(double ax, double ay, double bx, double by, double eps) {
  const double dot = ax * bx + ay * by, cross = std::abs(ax * by - ay * bx), adot = std::abs(dot);
  // |a|²|b|² = dot² + cross²: the same test of degeneracy as the norms'.
  const double ok = dot * dot + cross * cross > eps ? 1.0 : 0.0;
  const double lo = std::min(cross, adot), hi = std::max(cross, adot);
  const double t = lo / (hi > 0 ? hi : 1.0), s = t * t;
  // atan(t) on [0, 1] as t·P(t²), P of degree 9 fitted to the minimax error
  // (≤ 9·10⁻¹⁰ rad; scripts/fit-atan.py), branch-free so that the loop vectorises.
  const double p =
      ((((((((-0.0015093030059131624 * s + 0.009567339658736948) * s - 0.02849077530625476) * s + 0.05502810076102567) *
               s -
           0.08213761725054662) *
              s +
          0.10878009962751982) *
             s -
         0.14247222693255057) *
            s +
        0.19996436816340377) *
           s -
       0.3333318037723456) *
          s +
      0.999999980560421;
  double r = t * p;
  r = cross > adot ? 0.5 * std::numbers::pi - r : r;
  r = dot < 0 ? std::numbers::pi - r : r;
  return ok * r;
}

/// Per segment k = 0..m-2 its terms (segment_terms), and per interior
/// waypoint i = k + 1 its turning (the segment into it is segment k), in one
/// plain array pass with restrict pointers that the compiler vectorises: the
/// two share the segment's differences, and their square roots and divisions
/// overlap.
EVOPROG_VECTOR_CLONES void segment_pass(const double* __restrict X, const double* __restrict Y,
                                        const double* __restrict Z, int m, double tiny, double* __restrict seg,
                                        double* __restrict cv, double* __restrict gv, double* __restrict tv) {
  const double gx = X[m - 1], gy = Y[m - 1];
  const double eps = tiny * tiny * tiny * tiny;
  int k = 0;
  for (; k < m - 2; ++k) {
    const double dx = X[k + 1] - X[k], dy = Y[k + 1] - Y[k], dz = Z[k + 1] - Z[k];
    segment_terms(dx, dy, dz, Z[k], tiny, seg[k], cv[k], gv[k]);
    tv[k + 1] = turning_angle(dx, dy, gx - X[k + 1], gy - Y[k + 1], eps);
  }
  for (; k < m - 1; ++k)
    segment_terms(X[k + 1] - X[k], Y[k + 1] - Y[k], Z[k + 1] - Z[k], Z[k], tiny, seg[k], cv[k], gv[k]);
}

/// The sums and maxima of one path. Each runs in four lanes (lane l takes the
/// terms k ≡ l mod 4 in path order, the remainder goes to lane 0) that are
/// combined in a fixed order at the end: the same bits on every code path, and
/// the loop vectorises where one chain of additions would not.
struct PathSums {
  double total, turning, altitude, climb, glide;
};

EVOPROG_VECTOR_CLONES PathSums path_sums(const double* __restrict seg, const double* __restrict tv,
                                         const double* __restrict cv, const double* __restrict gv,
                                         const double* __restrict Z, const double* __restrict G, int m,
                                         double* __restrict C) {
  for (int k = 0; k < m; ++k) C[k] = Z[k] - G[k];
  // Segments k = 0..m-2: length, climb and glide; the turning at waypoint k (tv[0] = 0);
  // waypoints k = 1..m-1: flight altitude (eq. `flight_altitude`).
  const int n = m - 1;
  double t[4] = {0, 0, 0, 0}, u[4] = {0, 0, 0, 0}, a[4] = {0, 0, 0, 0}, c[4] = {0, 0, 0, 0}, g[4] = {0, 0, 0, 0};
  int k = 0;
  for (; k + 4 <= n; k += 4)
    for (int l = 0; l < 4; ++l) {
      t[l] += seg[k + l];
      u[l] += tv[k + l];
      a[l] += std::max(0.0, C[k + l + 1]);
      c[l] = std::max(c[l], cv[k + l]);
      g[l] = std::max(g[l], gv[k + l]);
    }
  for (; k < n; ++k) {
    t[0] += seg[k];
    u[0] += tv[k];
    a[0] += std::max(0.0, C[k + 1]);
    c[0] = std::max(c[0], cv[k]);
    g[0] = std::max(g[0], gv[k]);
  }
  return {(t[0] + t[1]) + (t[2] + t[3]), (u[0] + u[1]) + (u[2] + u[3]), (a[0] + a[1]) + (a[2] + a[3]),
          std::max(std::max(c[0], c[1]), std::max(c[2], c[3])), std::max(std::max(g[0], g[1]), std::max(g[2], g[3]))};
}

/// The largest of `req - C[k]` over k in [k0, k1), in four lanes (max is exact in
/// any order: NaN is skipped as in one lane, and the caller clamps -0 to 0).
EVOPROG_VECTOR_CLONES double max_shortfall(const double* __restrict C, int k0, int k1, double req, double init) {
  double lane[4] = {init, init, init, init};
  int k = k0;
  for (; k + 4 <= k1; k += 4)
    for (int l = 0; l < 4; ++l) lane[l] = std::max(lane[l], req - C[k + l]);
  for (; k < k1; ++k) lane[0] = std::max(lane[0], req - C[k]);
  return std::max(std::max(lane[0], lane[1]), std::max(lane[2], lane[3]));
}

/// Waypoints per chunk of the threat culling (evaluate).
constexpr int kChunk = 8;

/// The bounding boxes of the path's chunks of waypoints (evaluate), one array
/// per bound.
struct ChunkBoxes {
  const double *x0, *x1, *y0, *y1, *z0, *z1;
  int chunks;
};

/// The squared distance from point (px, py, pz) to every chunk's box, in one
/// pass over the chunks that vectorises (element-wise: the same bits on every
/// code path).
EVOPROG_VECTOR_CLONES void cull_pass(const ChunkBoxes& b, double px, double py, double pz, double* __restrict d2) {
  const double* __restrict x0 = b.x0, * __restrict x1 = b.x1, * __restrict y0 = b.y0, * __restrict y1 = b.y1, * __restrict z0 = b.z0, * __restrict z1 = b.z1;
  for (int c = 0; c < b.chunks; ++c) {
    const double dx = std::max(std::max(x0[c] - px, 0.0), px - x1[c]);
    const double dy = std::max(std::max(y0[c] - py, 0.0), py - y1[c]);
    const double dz = std::max(std::max(z0[c] - pz, 0.0), pz - z1[c]);
    d2[c] = dx * dx + dy * dy + dz * dz;
  }
}

/// The bounding box of every chunk of kChunk waypoints and the waypoint
/// before it (its first segment), into b[0..6·chunks) as x0, x1, y0, y1, z0,
/// z1 arrays of `chunks` each (ChunkBoxes). Minima and maxima are exact, so
/// every code path gives the same bits.
EVOPROG_VECTOR_CLONES void chunk_boxes(const double* __restrict X, const double* __restrict Y,
                                       const double* __restrict Z, int m, double* __restrict b) {
  const int chunks = (m + kChunk - 1) / kChunk;
  for (int c = 0; c < chunks; ++c) {
    const int k0 = std::max(0, c * kChunk - 1), k1 = std::min(m, (c + 1) * kChunk);
    double x0 = X[k0], x1 = X[k0], y0 = Y[k0], y1 = Y[k0], z0 = Z[k0], z1 = Z[k0];
    for (int k = k0 + 1; k < k1; ++k) {
      x0 = std::min(x0, X[k]), x1 = std::max(x1, X[k]);
      y0 = std::min(y0, Y[k]), y1 = std::max(y1, Y[k]);
      z0 = std::min(z0, Z[k]), z1 = std::max(z1, Z[k]);
    }
    b[c] = x0, b[chunks + c] = x1, b[2 * chunks + c] = y0, b[3 * chunks + c] = y1, b[4 * chunks + c] = z0,
    b[5 * chunks + c] = z1;
  }
}

/// How many of the n points (x, y) lie outside the mission range: [0, L] x
/// [ylo, yhi] in the rotated frame fr (Frame::to_rotated's arithmetic) or
/// outside the mission space `space`. Branch-free, so that it vectorises.
EVOPROG_VECTOR_CLONES int outside_range(const double* __restrict x, const double* __restrict y, int n, const Frame& fr,
                                        double L, double ylo, double yhi, const Rect& space) {
  const double ox = fr.origin.x, oy = fr.origin.y, c = fr.cos_t, s = fr.sin_t;
  int outside = 0;
  for (int i = 0; i < n; ++i) {
    const double dx = x[i] - ox, dy = y[i] - oy;
    const double rx = dx * c + dy * s, ry = -dx * s + dy * c;
    const bool in = (rx >= 0) & (rx <= L) & (ry >= ylo) & (ry <= yhi) & (space.x0 <= x[i]) & (x[i] <= space.x1) &
                    (space.y0 <= y[i]) & (y[i] <= space.y1);
    outside += in ? 0 : 1;
  }
  return outside;
}

/// Scratch arrays of one evaluation, on the stack up to 1024 waypoints.
struct Scratch {
  static constexpr int kStack = 1024;
  double buf[7 * kStack];
  std::vector<double> heap;
  double *ground, *seg, *climb, *glide, *turn, *flag, *clearance;
  explicit Scratch(int m) {
    double* b = buf;
    if (m > kStack) {
      heap.resize(7 * static_cast<std::size_t>(m));
      b = heap.data();
    }
    ground = b, seg = b + m, climb = b + 2 * m, glide = b + 3 * m, turn = b + 4 * m, flag = b + 5 * m,
    clearance = b + 6 * m;
  }
};

}  // namespace

double PaperCost::reference_evaluation_s(int m) const {
  const Scenario& sc = mission_->scenario();
  const double sites = static_cast<double>(sc.radars.size() + sc.missiles.size());
  const double zones = static_cast<double>(sc.no_fly_zones.size());
  // Fitted with the other rates of an evaluation to the wall time of planner
  // runs (scripts/fit-evaluation-rates.py, docs/speed.md "The evaluation's
  // rates fitted to planner runs"; 6.8, 0.37 and 0.15 ns before, from
  // microbenchmarks on the Zen 4, before the culling's chunk boxes got cheaper).
  return (4.23e-9 + 0.087e-9 * sites + 0.16e-9 * zones) * m;
}

double PaperCost::reference_work_s(const PathWork& w) const {
  // Per waypoint tested against a threat (a chunk near a site or zone: the
  // distance or rectangle test, a branch the path makes unpredictable) and per
  // radar term computed (the mask lookup, attitude, RCS, detection
  // probability); fitted with the other rates of an evaluation
  // (scripts/fit-evaluation-rates.py; 5.4 and 18.6 ns before, docs/speed.md
  // "The model counts where the path flies").
  return 6.0e-9 * static_cast<double>(w.threat_pairs) + 28.5e-9 * static_cast<double>(w.radar_terms);
}

void PaperCost::evaluate(const Path3& control, const Path3& w, Evaluation& out) const {
  const Scenario& sc = mission_->scenario();
  const Terrain& terrain = mission_->terrain();
  const int m = static_cast<int>(w.size());
  const double* __restrict X = w.x.data();
  const double* __restrict Y = w.y.data();
  const double* __restrict Z = w.z.data();
  const double H = sc.safe_height;
  const double tiny = 1e-12 * std::max(1.0, sc.extent());
  Scratch sp(m);
  double* __restrict G = sp.ground;
  double* __restrict seg = sp.seg;
  double* __restrict cv = sp.climb;
  double* __restrict gv = sp.glide;
  double* __restrict tv = sp.turn;

  // Segments (plain array passes, which the compiler vectorises): 3-D length
  // (eq. `length`) and the slope against the climb and glide limits at the
  // height where the segment starts (eqs. `climbing`, `gliding`, `s_k`).
  segment_pass(X, Y, Z, m, tiny, seg, cv, gv, tv);

  // The ground under every waypoint, in one vectorised pass.
  terrain.heights_at(X, Y, m, G);

  // Path length (eq. `length`), turning (eq. `turning_angle`), flight altitude
  // (eq. `flight_altitude`, waypoints 2..m) and the largest climb and glide
  // violations; C[k] = z_k - G(x_k, y_k), the clearance.
  double* __restrict C = sp.clearance;
  tv[0] = 0.0;
  const PathSums sum = path_sums(seg, tv, cv, gv, Z, G, m, C);
  const double total = sum.total, turning = sum.turning, climb = sum.climb, glide = sum.glide;
  const double altitude = sum.altitude;

  // g3 with take-off and landing: the required clearance rises from 0 at the
  // start to H over the take-off length and falls back to 0 over the landing
  // length (docs/model.md, "Take-off and landing"). Only the waypoints within
  // those lengths of either end need their distance along the path; every
  // other one must clear H.
  const double inv_to = H / std::max(takeoff_length(total), tiny);
  const double inv_ld = H / std::max(landing_length(total), tiny);
  double min_height = -1e300;
  int ks = 0;  // from the start: the take-off
  for (double along = 0;; along += seg[ks++]) {
    const double req = std::min(H, std::min(along * inv_to, (total - along) * inv_ld));
    min_height = std::max(min_height, std::max(req, 0.0) - C[ks]);
    if (along * inv_to >= H || ks == m - 1) break;
  }
  int ke = m - 1;  // from the goal: the landing
  for (double back = 0; ke > ks; back += seg[--ke]) {
    const double req = std::min(H, std::min(back * inv_ld, (total - back) * inv_to));
    min_height = std::max(min_height, std::max(req, 0.0) - C[ke]);
    if (back * inv_ld >= H) break;
  }
  // The waypoints strictly between must clear H.
  if (ke - ks > 1) min_height = max_shortfall(C, ks + 1, ke, H, min_height);
  const double ddx = X[m - 1] - X[0], ddy = Y[m - 1] - Y[0], ddz = Z[m - 1] - Z[0];
  out.f.length = total / std::sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
  out.f.altitude = altitude / m;
  out.f.turning = turning;

  // Threats are culled by chunks of waypoints: each chunk's bounding box
  // (including the waypoint before it, for segments) is tested against a
  // site's sphere or a zone's rectangle, and only the chunks that meet it pay
  // the per-waypoint work.
  constexpr int K = kChunk;
  const int chunks = (m + K - 1) / K;
  constexpr int kStackChunks = (Scratch::kStack + K - 1) / K;
  double box_stack[7 * kStackChunks];
  std::vector<double> box_heap;
  double* bb = box_stack;
  if (chunks > kStackChunks) {
    box_heap.resize(7 * static_cast<std::size_t>(chunks));
    bb = box_heap.data();
  }
  // Structure of arrays: x0, x1, y0, y1, z0, z1 of every chunk, then the
  // squared distances of one site to them (cull_pass).
  double *bx0 = bb, *bx1 = bb + chunks, *by0 = bb + 2 * chunks, *by1 = bb + 3 * chunks, *bz0 = bb + 4 * chunks,
         *bz1 = bb + 5 * chunks, *near2 = bb + 6 * chunks;
  chunk_boxes(X, Y, Z, m, bb);
  const ChunkBoxes boxes{bx0, bx1, by0, by1, bz0, bz1, chunks};

  // Missiles (eqs. `missile`, `f_missile`), waypoints 2..m.
  double missile = 0;
  long pairs = 0, terms = 0;  // Evaluation::work
  for (const auto& ms : missiles_) {
    cull_pass(boxes, ms.x, ms.y, ms.z, near2);
    for (int c = 0; c < chunks; ++c) {
      if (near2[c] > ms.r2) continue;
      const int j0 = std::max(1, c * K), e = std::min(m, (c + 1) * K);
      pairs += e - j0;
      for (int j = j0; j < e; ++j) {
        const double dx = X[j] - ms.x, dy = Y[j] - ms.y, dz = Z[j] - ms.z;
        const double d2 = dx * dx + dy * dy + dz * dz;
        // Branch-free: a far waypoint adds +0, which leaves the sum's bits as they are.
        missile += d2 <= ms.r2 ? ms.r4 / (ms.r4 + d2 * d2) : 0.0;
      }
    }
  }

  // Radar (eqs. `p_radar`, `RCS`, `radar`) with the terrain mask, waypoints 2..m.
  double radar = 0;
  if (!radars_.empty()) {
    const double a2 = rcs_.a2, b2 = rcs_.b2, c2 = rcs_.c2, inv_sqrt_k = rcs_.inv_sqrt_k;
    // The UAV's attitude at a waypoint, computed on first need.
    struct Attitude {
      double vx, vy, vz, inv_v2, inv_vh, sin_phi, cos_phi;
    };
    Attitude att_stack[Scratch::kStack];
    std::vector<Attitude> att_heap;
    Attitude* att = att_stack;
    if (m > Scratch::kStack) {
      att_heap.resize(m);
      att = att_heap.data();
    }
    std::fill(sp.flag, sp.flag + m, 0.0);
    auto attitude = [&](int j) -> const Attitude& {
      Attitude& A = att[j];
      if (sp.flag[j] != 0.0) return A;
      sp.flag[j] = 1.0;
      // Velocity along the segment leaving the waypoint (arriving, at the goal).
      const int s0 = j < m - 1 ? j : j - 1;
      A.vx = X[s0 + 1] - X[s0], A.vy = Y[s0 + 1] - Y[s0], A.vz = Z[s0 + 1] - Z[s0];
      const double vh = std::max(std::sqrt(A.vx * A.vx + A.vy * A.vy), tiny);
      A.inv_vh = 1.0 / vh;
      A.inv_v2 = 1.0 / std::max(A.vx * A.vx + A.vy * A.vy + A.vz * A.vz, tiny * tiny);
      // Roll φ: the bank of a coordinated turn, tan φ = κ·ρ, from the Menger
      // curvature κ of waypoints j-1, j, j+1 (docs/model.md).
      A.sin_phi = 0, A.cos_phi = 1;
      if (j < m - 1) {
        const double ax = X[j] - X[j - 1], ay = Y[j] - Y[j - 1];
        const double ex = X[j + 1] - X[j - 1], ey = Y[j + 1] - Y[j - 1];
        const double den = std::sqrt((ax * ax + ay * ay) * (ex * ex + ey * ey)) * vh;
        const double tphi = den > tiny * tiny * tiny ? 2.0 * (ax * A.vy - ay * A.vx) / den * roll_scale_ : 0.0;
        A.cos_phi = 1.0 / std::sqrt(1.0 + tphi * tphi);
        A.sin_phi = tphi * A.cos_phi;
      }
      return A;
    };
    for (const auto& rs : radars_) {
      cull_pass(boxes, rs.x, rs.y, rs.z, near2);
      for (int c = 0; c < chunks; ++c) {
        if (near2[c] > rs.r2) continue;
        const int j0 = std::max(1, c * K), e = std::min(m, (c + 1) * K);
        pairs += e - j0;
        for (int j = j0; j < e; ++j) {
          const double x = X[j], y = Y[j], z = Z[j];
          const double rx = rs.x - x, ry = rs.y - y, rz = rs.z - z;
          const double d2 = rx * rx + ry * ry + rz * rz;
          if (d2 > rs.r2) continue;
          if (z <= rs.mask.min_visible(x, y)) continue;  // hidden by the terrain
          ++terms;
          const Attitude& A = attitude(j);
          // ψe, the angle between velocity and sight line: cos ψe = β_z, sin ψe = α_z.
          const double vr = A.vx * rx + A.vy * ry + A.vz * rz;
          const double beta_z2 = d2 > 0 ? vr * vr * A.inv_v2 / d2 : 1.0;
          const double alpha_z2 = std::max(0.0, 1.0 - beta_z2);
          // φe = φ - atan(tan θ / sin ψ), θ the elevation and ψ the azimuth of the
          // sight line from the heading; tan θ·|r_h| = r_z and sin ψ·|r_h| = q.
          const double q = (A.vx * ry - A.vy * rx) * A.inv_vh;
          const double nrm2 = rz * rz + q * q;
          double cos_g = 1, sin_g = 0;
          if (nrm2 > 1e-300) {
            const double inv = 1.0 / std::sqrt(nrm2);
            cos_g = std::abs(q) * inv;
            sin_g = (q >= 0 ? rz : -rz) * inv;
          }
          const double alpha_phi = A.sin_phi * cos_g - A.cos_phi * sin_g;
          const double beta_phi = A.cos_phi * cos_g + A.sin_phi * sin_g;
          // Eq. `RCS`: π a²b²c² / sqrt(T), T = (a α_z β_φ)² + (b α_z α_φ)² + (c β_z)².
          const double T = alpha_z2 * (a2 * beta_phi * beta_phi + b2 * alpha_phi * alpha_phi) + c2 * beta_z2;
          // Eq. `p_radar` with d in units of the radar's range (docs/model.md).
          const double dh2 = d2 * rs.inv_r * rs.inv_r;
          double ratio;  // (d̂⁴ / RCS)^ζ1
          if (radar_.zeta1 == 0.5) {
            ratio = dh2 * std::sqrt(std::sqrt(T)) * inv_sqrt_k;  // d̂²·T^¼ / sqrt(π a²b²c²)
          } else {
            const double rcs = std::numbers::pi * a2 * b2 * c2 / std::sqrt(T);
            ratio = std::pow(dh2 * dh2 / rcs, radar_.zeta1);
          }
          radar += 1.0 / (1.0 + radar_.zeta2 * ratio);
        }
      }
    }
  }
  out.f.radar = radar;
  out.f.missile = missile;

  // h1 (eq. `NFZ`): waypoints strictly inside a no-fly zone (each counted once),
  // and the segments that cross one (counted into h1 under the strict rule).
  int inside = 0, crossing = 0;
  if (!nfz_.empty()) {
    char in_stack[Scratch::kStack], cross_stack[Scratch::kStack];
    std::vector<char> heap_flags;
    char *in = in_stack, *cr = cross_stack;
    if (m > Scratch::kStack) {
      heap_flags.assign(2 * static_cast<std::size_t>(m), 0);
      in = heap_flags.data(), cr = heap_flags.data() + m;
    } else {
      std::fill(in, in + m, 0);
      std::fill(cr, cr + m, 0);
    }
    for (const auto& r : nfz_)
      for (int c = 0; c < chunks; ++c) {
        if (bx1[c] <= r.x0 || bx0[c] >= r.x1 || by1[c] <= r.y0 || by0[c] >= r.y1) continue;
        const int k0 = c * K, e = std::min(m, (c + 1) * K);
        pairs += e - k0;
        for (int k = k0; k < e; ++k) {
          if (r.contains_open(X[k], Y[k])) in[k] = 1;
          if (k == 0 || cr[k]) continue;
          const double x0 = std::min(X[k - 1], X[k]), x1 = std::max(X[k - 1], X[k]);
          const double y0 = std::min(Y[k - 1], Y[k]), y1 = std::max(Y[k - 1], Y[k]);
          if (x1 <= r.x0 || x0 >= r.x1 || y1 <= r.y0 || y0 >= r.y1) continue;
          cr[k] = segment_hits(X[k - 1], Y[k - 1], X[k], Y[k], r) ? 1 : 0;
        }
      }
    for (int k = 0; k < m; ++k) inside += in[k], crossing += cr[k];
  }

  // h2 (eq. `mission_range`): control points (start and goal excluded) outside
  // the mission range [0, |ST|] x [y_min, y_max] of the rotated frame or the mission space.
  const int out_of_range =
      outside_range(control.x.data() + 1, control.y.data() + 1, static_cast<int>(control.size()) - 2, mission_->frame(),
                    mission_->length(), mission_->y_min(), mission_->y_max(), range_bounds_);

  out.g.climb = climb;
  out.g.glide = glide;
  out.g.min_height = std::max(0.0, min_height);
  out.g.no_fly = inside + (sc.no_fly_rule == NoFlyRule::Segments ? crossing : 0);
  out.g.range = out_of_range;
  out.no_fly_segments = crossing;
  out.work = {pairs, terms};
  const Weights& wt = sc.weights;
  out.fitness = wt[0] * out.f.length + wt[1] * out.f.altitude + wt[2] * out.f.radar + wt[3] * out.f.missile +
                wt[4] * out.f.turning;
  out.success = is_success(out.g);
}

int Constraints::violated() const {
  int n = 0;
  for (double v : as_array()) n += is_violated(v) ? 1 : 0;
  return n;
}

bool is_success(const Constraints& g) {
  int n = 0;
  double worst = 0;
  for (double v : g.as_array())
    if (Constraints::is_violated(v)) {
      ++n;
      worst = std::max(worst, v);
    }
  return n == 0 || (n == 1 && worst <= 0.1 + Constraints::kTolerance);
}

}  // namespace evoprog
