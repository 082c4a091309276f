// The four smoothers of paper section III.B ("path smoother and fitness"):
// Bezier, clamped cubic B-spline, RTS (Kalman + Rauch-Tung-Striebel) smoother
// and tangent-circle curve. See docs/smoothers.md for the constructions.
#include "evoprog/path/smoother.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "../core/vector_clones.hpp"
#include "evoprog/core/error.hpp"

namespace evoprog {
namespace {

// Throws unless `points` has the N points the smoother was built for; cheap
// enough for the hot loop.
void check_input(const Smoother& s, const Path3& points, const Path3& out) {
  const auto n = static_cast<std::size_t>(s.num_points());
  if (points.x.size() != n || points.y.size() != n || points.z.size() != n) {
    throw InputError(std::string("smoother '") + std::string(to_string(s.kind())) + "': built for " +
                     std::to_string(n) + " points, got x/y/z arrays of sizes " + std::to_string(points.x.size()) + "/" +
                     std::to_string(points.y.size()) + "/" + std::to_string(points.z.size()));
  }
  if (&points == &out) {
    throw InputError(std::string("smoother '") + std::string(to_string(s.kind())) +
                     "': `points` and `out` must be different Path3 objects");
  }
}

// Copies the first and last input point onto the first and last waypoint.
void pin_endpoints(const Path3& points, Path3& out) {
  const std::size_t n = points.size();
  const std::size_t m = out.size();
  out.x[0] = points.x[0];
  out.y[0] = points.y[0];
  out.z[0] = points.z[0];
  out.x[m - 1] = points.x[n - 1];
  out.y[m - 1] = points.y[n - 1];
  out.z[m - 1] = points.z[n - 1];
}

// The B-spline's waypoints go in blocks of kBlock (bspline4_map): each
// block's sums stay in registers while its control points are added.
constexpr int kBlock = 8;
// kBlock doubles as one value (GCC's vector extension): each code path lowers
// its operations element-wise to its own registers (one AVX-512, two AVX2 or
// four SSE2 registers), so they give the same bits on every path.
using Lanes = double __attribute__((vector_size(kBlock * sizeof(double))));

// v = p[0..kBlock) (any alignment). An out-parameter: a function that
// returned Lanes would pass them differently with and without AVX-512.
inline void load_lanes(Lanes& v, const double* p) { __builtin_memcpy(&v, p, sizeof v); }

// Stores the first `lanes` of a block's sums at out[0..lanes).
inline void store_block(const Lanes& s, int lanes, double* __restrict out) {
  if (lanes == kBlock) {
    __builtin_memcpy(out, &s, sizeof s);
  } else {
    for (int l = 0; l < lanes; ++l) out[l] = s[l];
  }
}

// out = W * points with W stored column by column (wt[i * m + j], the weight of
// point i in waypoint j): for each input point one contiguous axpy over all
// waypoints. It vectorises without reassociating any sum: every waypoint is
// w_0 p_0 + w_1 p_1 + ... in that order, the same bits on every code path.
// (Register-blocking over waypoints measured slower: with SSE2 on the Zen 4
// of 2026-12-18; with blocks of 8 in registers on the Zen 5 of 2026-12-24,
// 18 % faster at 16 x 70 and 30 % slower at 126 x 620, where the blocks read
// the 625 kB matrix with a stride of m.)
EVOPROG_VECTOR_CLONES void linear_map(const double* __restrict wt, int n, int m, const double* __restrict px,
                                      const double* __restrict py, const double* __restrict pz, double* __restrict ox,
                                      double* __restrict oy, double* __restrict oz) {
  for (int j = 0; j < m; ++j) {
    ox[j] = wt[j] * px[0];
    oy[j] = wt[j] * py[0];
    oz[j] = wt[j] * pz[0];
  }
  for (int i = 1; i < n; ++i) {
    const double* __restrict w = wt + static_cast<std::ptrdiff_t>(i) * m;
    const double x = px[i], y = py[i], z = pz[i];
    for (int j = 0; j < m; ++j) {
      ox[j] += w[j] * x;
      oy[j] += w[j] * y;
      oz[j] += w[j] * z;
    }
  }
}

// The cubic B-spline's waypoints: waypoint j is w0 p_f + w1 p_{f+1} + w2
// p_{f+2} + w3 p_{f+3}, f = first[j], summed in that order. The waypoints go
// in blocks of kBlock: block b's lanes l are waypoints j = kBlock·b + l, and
// the control points that enter any of them are lo[b]..hi[b]. For each of
// those, in order, `wu` holds kBlock weights and then kBlock flags: lane l adds
// w_l p_i where flag l is set (i - first[j] in 0..3) and keeps its sum where
// not. Each lane's sum starts at -0, and -0 + y = y for every y (±0, NaN and
// infinities included), so every waypoint is the sum above to the bit, on
// every code path. The sums stay in registers for a whole block, with
// contiguous loads and no indexed ones; the loop over control points with
// each one's run of waypoints (2026-12-22) stored and reloaded sums at
// offsets that vary from one point to the next.
EVOPROG_VECTOR_CLONES void bspline4_map(const int* __restrict lo, const int* __restrict hi, const double* __restrict wu,
                                        int m, const double* __restrict px, const double* __restrict py,
                                        const double* __restrict pz, double* __restrict ox, double* __restrict oy,
                                        double* __restrict oz) {
  const int blocks = (m + kBlock - 1) / kBlock;
  for (int b = 0; b < blocks; ++b) {
    Lanes sx = Lanes{} - 0.0, sy = sx, sz = sx;  // every lane -0
    for (int i = lo[b]; i <= hi[b]; ++i, wu += 2 * kBlock) {
      Lanes w, flag;
      load_lanes(w, wu);
      load_lanes(flag, wu + kBlock);
      const auto add = flag != Lanes{};
      // Both sums computed, one kept per lane (a select: no branch).
      sx = add ? sx + w * px[i] : sx;
      sy = add ? sy + w * py[i] : sy;
      sz = add ? sz + w * pz[i] : sz;
    }
    const int j0 = b * kBlock, lanes = std::min(kBlock, m - j0);
    store_block(sx, lanes, ox + j0), store_block(sy, lanes, oy + j0), store_block(sz, lanes, oz + j0);
  }
}

// A smoother that is a fixed linear map out = W * points (Bezier, RTS).
class LinearSmoother : public Smoother {
 public:
  void smooth(const Path3& points, Path3& out) const final {
    check_input(*this, points, out);
    out.resize(static_cast<std::size_t>(m_));
    linear_map(wt_.data(), n_, m_, points.x.data(), points.y.data(), points.z.data(), out.x.data(), out.y.data(),
               out.z.data());
    pin_endpoints(points, out);
  }

 protected:
  LinearSmoother(int n, int m) : Smoother(n, m), wt_(static_cast<std::size_t>(n) * static_cast<std::size_t>(m)) {}
  // Weight of input point i in waypoint j, stored at wt_[i * m + j]: the
  // transpose of the m x N matrix, row-major, so that smooth() runs over
  // contiguous memory.
  double& weight(int j, int i) { return wt_[static_cast<std::size_t>(i) * static_cast<std::size_t>(m_) + j]; }

 private:
  std::vector<double> wt_;
};

// Bezier curve of degree N-1 with the N points as control polygon, sampled at
// u_j = j/(m-1) (paper III.B, "Bezier curve").
class BezierSmoother final : public LinearSmoother {
 public:
  BezierSmoother(int n, int m) : LinearSmoother(n, m) {
    // Bernstein values by the de Casteljau triangle on unit vectors:
    // B_{i,k}(u) = (1-u) B_{i,k-1}(u) + u B_{i-1,k-1}(u). Only convex
    // combinations of non-negative numbers, so no overflow or cancellation
    // for any N; O(m N^2) once.
    std::vector<double> b(static_cast<std::size_t>(n));
    for (int j = 0; j < m; ++j) {
      const double u = static_cast<double>(j) / (m - 1);
      const double v = static_cast<double>(m - 1 - j) / (m - 1);
      std::fill(b.begin(), b.end(), 0.0);
      b[0] = 1.0;
      for (int k = 1; k < n; ++k) {
        for (int i = k; i >= 1; --i) b[i] = v * b[i] + u * b[i - 1];
        b[0] *= v;
      }
      // Subnormal weights are zero to working precision and slow down smooth().
      for (int i = 0; i < n; ++i) weight(j, i) = b[i] < DBL_MIN ? 0.0 : b[i];
    }
  }
  SmootherKind kind() const override { return SmootherKind::Bezier; }
};

// Clamped (open uniform) B-spline of degree min(3, N-1) with the N points as
// control polygon, sampled at u_j = j/(m-1) (paper III.B, "cubic B-spline").
class BSplineSmoother final : public Smoother {
 public:
  BSplineSmoother(int n, int m)
      : Smoother(n, m),
        degree_(std::min(3, n - 1)),
        width_(degree_ + 1),
        first_(static_cast<std::size_t>(m)),
        w_(static_cast<std::size_t>(m)) {
    const int p = degree_;
    const int spans = n - p;  // number of non-empty knot intervals
    // Knots t_0..t_{n+p}: p+1 zeros, interior (i-p)/spans, p+1 ones.
    std::vector<double> t(static_cast<std::size_t>(n + p + 1));
    for (int i = 0; i <= n + p; ++i) {
      t[i] = i <= p ? 0.0 : (i >= n ? 1.0 : static_cast<double>(i - p) / spans);
    }
    for (int j = 0; j < m; ++j) {
      const double u = static_cast<double>(j) / (m - 1);
      int span = p + static_cast<int>(std::floor(u * spans));
      span = std::clamp(span, p, n - 1);
      const double uc = std::clamp(u, t[span], t[span + 1]);
      // Cox-de Boor, non-zero functions only (Piegl & Tiller, The NURBS Book, A2.2).
      std::array<double, 4> basis{1.0, 0.0, 0.0, 0.0};
      std::array<double, 4> left{}, right{};
      for (int d = 1; d <= p; ++d) {
        left[d] = uc - t[span + 1 - d];
        right[d] = t[span + d] - uc;
        double saved = 0.0;
        for (int r = 0; r < d; ++r) {
          const double tmp = basis[r] / (right[r + 1] + left[d - r]);
          basis[r] = saved + right[r + 1] * tmp;
          saved = left[d - r] * tmp;
        }
        basis[d] = saved;
      }
      first_[j] = span - p;
      w_[j] = basis;
    }
    if (width_ == 4) {
      // Each block's control points and their weights and flags (bspline4_map).
      const int blocks = (m + kBlock - 1) / kBlock;
      lo_.resize(static_cast<std::size_t>(blocks));
      hi_.resize(static_cast<std::size_t>(blocks));
      for (int b = 0; b < blocks; ++b) {
        const int j0 = b * kBlock, j1 = std::min(m, j0 + kBlock);
        lo_[b] = first_[j0];
        hi_[b] = first_[j1 - 1] + 3;  // first[j] grows with j
        for (int i = lo_[b]; i <= hi_[b]; ++i) {
          const std::size_t at = wu_.size();
          wu_.resize(at + 2 * kBlock, 0.0);
          for (int j = j0; j < j1; ++j) {
            const int k = i - first_[j];
            if (k < 0 || k > 3) continue;
            wu_[at + (j - j0)] = w_[j][k];
            wu_[at + kBlock + (j - j0)] = 1.0;
          }
        }
      }
    }
  }
  SmootherKind kind() const override { return SmootherKind::BSpline; }

  void smooth(const Path3& points, Path3& out) const override {
    check_input(*this, points, out);
    const auto m = static_cast<std::size_t>(m_);
    out.resize(m);
    const double* __restrict px = points.x.data();
    const double* __restrict py = points.y.data();
    const double* __restrict pz = points.z.data();
    if (width_ == 4) {
      bspline4_map(lo_.data(), hi_.data(), wu_.data(), m_, px, py, pz, out.x.data(), out.y.data(), out.z.data());
    } else {
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t f = static_cast<std::size_t>(first_[j]);
        double sx = 0.0, sy = 0.0, sz = 0.0;
        for (int k = 0; k < width_; ++k) {
          sx += w_[j][k] * px[f + k];
          sy += w_[j][k] * py[f + k];
          sz += w_[j][k] * pz[f + k];
        }
        out.x[j] = sx;
        out.y[j] = sy;
        out.z[j] = sz;
      }
    }
    pin_endpoints(points, out);
  }

 private:
  int degree_;                            // min(3, N-1)
  int width_;                             // non-zero basis functions per waypoint
  std::vector<int> first_;                // index of the first of them, per waypoint
  std::vector<std::array<double, 4>> w_;  // their values (unused tail zero)
  // Width 4 (bspline4_map): block b's control points lo_[b]..hi_[b], and for
  // each of them kBlock weights and kBlock flags.
  std::vector<int> lo_, hi_;
  std::vector<double> wu_;
};

// Dimensionless smoothing ratio of the RTS smoother, lambda = r / (q h^3):
// interior measurement variance r over process-noise intensity q times the
// cube of the measurement spacing h (in time steps). It is the weight of the
// curvature penalty of the equivalent cubic smoothing spline in units where
// the points are one apart, so the shape depends neither on m nor on the
// coordinate scale. At 0.01 an alternating zig-zag (the roughest input) keeps
// about two thirds of its amplitude at the points, and 16 points on a half
// circle are followed to 0.2 % of the radius; 0 would interpolate the points
// (natural cubic spline), large values tend to the straight start-goal chord.
constexpr double kRtsSmoothing = 0.01;

// Kalman filter + Rauch-Tung-Striebel smoother with a white-noise-acceleration
// model over m time steps (paper III.B, "RTS smoother").
class RtsSmoother final : public LinearSmoother {
 public:
  RtsSmoother(int n, int m) : LinearSmoother(n, m) {
    // Per axis: state (position, velocity), dt = 1 step, F = [1 1; 0 1],
    // Q = q [1/3 1/2; 1/2 1], H = [1 0]. Axes are independent and identical,
    // so one scalar-coordinate pass gives the matrix for x, y and z.
    const double h = static_cast<double>(m - 1) / (n - 1);
    const double r = 1.0;
    const double q = r / (kRtsSmoothing * h * h * h);
    const double q11 = q / 3.0, q12 = q / 2.0, q22 = q;
    const double det_q = q11 * q22 - q12 * q12;
    // Variance of the initial-velocity prior: 1e6 times what two interior
    // points one spacing apart tell about the velocity (r / h^2); wide enough
    // to be diffuse, narrow enough to keep the covariances well conditioned.
    const double v0 = 1e6 * r / (h * h);

    // Measurement time steps k_i = round(i (m-1) / (N-1)).
    std::vector<int> step(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      step[i] = static_cast<int>(std::lround(static_cast<double>(i) * (m - 1) / (n - 1)));
    }
    step[0] = 0;
    step[n - 1] = m - 1;

    // The means are linear in the N measurements: keep them as coefficient
    // vectors (position and velocity) over the unit measurement vectors.
    const auto nn = static_cast<std::size_t>(n);
    const auto mm = static_cast<std::size_t>(m);
    std::vector<double> fp(mm * nn), fv(mm * nn);  // filtered mean at step k
    std::vector<double> pp(mm * nn), pv(mm * nn);  // predicted mean at step k (k >= 1)
    std::vector<std::array<double, 4>> gain(mm);   // RTS gain G_k (k < m-1)
    std::vector<double> a(nn, 0.0), b(nn, 0.0);    // running mean: position, velocity

    // Covariance [c11 c12; c12 c22] with its determinant tracked separately,
    // so that the variances stay accurate next to the diffuse prior.
    double c11 = 0.0, c12 = 0.0, c22 = v0, det = 0.0;
    // Sequential scalar update with measurement i of variance rv.
    auto update = [&](int i, double rv) {
      const double s = c11 + rv;
      const double k1 = c11 / s, k2 = c12 / s;
      for (std::size_t t = 0; t < nn; ++t) {
        const double innov = (t == static_cast<std::size_t>(i) ? 1.0 : 0.0) - a[t];
        a[t] += k1 * innov;
        b[t] += k2 * innov;
      }
      const double new_det = det * rv / s;
      const double new22 = (det + c22 * rv) / s;
      c11 = c11 * rv / s;
      c12 = c12 * rv / s;
      c22 = new22;
      det = new_det;
    };
    // Step 0: the start is measured exactly, so the position is known
    // (variance 0). The initial velocity gets a wide prior centred on the
    // chord velocity (goal - start) / (m-1): still linear in the points, and
    // straight uniform input is reproduced exactly whatever the prior width.
    a[0] = 1.0;
    b[0] = -1.0 / (m - 1);
    b[nn - 1] += 1.0 / (m - 1);
    int next = 1;
    auto measure = [&](int k) {
      for (; next < n && step[next] == k; ++next) update(next, next == n - 1 ? 0.0 : r);
    };
    measure(0);
    std::copy(a.begin(), a.end(), fp.begin());
    std::copy(b.begin(), b.end(), fv.begin());
    for (int k = 1; k < m; ++k) {
      // Predict: x <- F x, P <- F P F' + Q, det(F P F') = det(P).
      const double f11 = c11 + 2.0 * c12 + c22, f12 = c12 + c22, f22 = c22;
      const double n11 = f11 + q11, n12 = f12 + q12, n22 = f22 + q22;
      const double n_det = det + det_q + f11 * q22 + f22 * q11 - 2.0 * f12 * q12;
      // RTS gain G = P_f F' P_pred^{-1}, with P_f the filtered covariance at k-1.
      const double g11 = c11 + c12, g12 = c12, g21 = c12 + c22, g22 = c22;  // P_f F'
      auto& g = gain[static_cast<std::size_t>(k - 1)];
      g[0] = (g11 * n22 - g12 * n12) / n_det;
      g[1] = (-g11 * n12 + g12 * n11) / n_det;
      g[2] = (g21 * n22 - g22 * n12) / n_det;
      g[3] = (-g21 * n12 + g22 * n11) / n_det;
      c11 = n11;
      c12 = n12;
      c22 = n22;
      det = n_det;
      for (std::size_t t = 0; t < nn; ++t) a[t] += b[t];
      const std::size_t row = static_cast<std::size_t>(k) * nn;
      std::copy(a.begin(), a.end(), pp.begin() + static_cast<std::ptrdiff_t>(row));
      std::copy(b.begin(), b.end(), pv.begin() + static_cast<std::ptrdiff_t>(row));
      measure(k);
      std::copy(a.begin(), a.end(), fp.begin() + static_cast<std::ptrdiff_t>(row));
      std::copy(b.begin(), b.end(), fv.begin() + static_cast<std::ptrdiff_t>(row));
    }
    // Backward pass: x_s(k) = x_f(k) + G_k (x_s(k+1) - x_pred(k+1)); a, b hold x_s(k+1).
    for (int i = 0; i < n; ++i) weight(m - 1, i) = a[i];
    for (int k = m - 2; k >= 0; --k) {
      const auto& g = gain[static_cast<std::size_t>(k)];
      const std::size_t row = static_cast<std::size_t>(k) * nn;
      const std::size_t next_row = row + nn;
      for (std::size_t t = 0; t < nn; ++t) {
        const double da = a[t] - pp[next_row + t];
        const double db = b[t] - pv[next_row + t];
        a[t] = fp[row + t] + g[0] * da + g[1] * db;
        b[t] = fv[row + t] + g[2] * da + g[3] * db;
      }
      for (int i = 0; i < n; ++i) weight(k, i) = a[static_cast<std::size_t>(i)];
    }
  }
  SmootherKind kind() const override { return SmootherKind::Rts; }
};

// One piece of the tangent-circle curve: a straight segment or a circular arc.
struct Piece {
  Vec3 a;             // start point
  Vec3 u;             // line: unit direction; arc: unit tangent at the start
  Vec3 nrm;           // arc: unit normal at the start, towards the centre
  double len = 0;     // arc length
  double radius = 0;  // arc radius (0 for a straight segment)
};

// Polyline with every interior corner filleted by a tangent circular arc,
// resampled uniformly in arc length (paper III.B, "tangent circle curve").
class TangentCircleSmoother final : public Smoother {
 public:
  TangentCircleSmoother(int n, int m) : Smoother(n, m) {}
  SmootherKind kind() const override { return SmootherKind::TangentCircle; }

  void smooth(const Path3& points, Path3& out) const override {
    check_input(*this, points, out);
    const auto n = static_cast<std::size_t>(n_);
    const auto m = static_cast<std::size_t>(m_);
    out.resize(m);
    // Per-thread scratch: allocates only when a thread first sees a larger N,
    // and keeps the smoother itself stateless and shareable.
    thread_local std::vector<Piece> pieces;
    pieces.clear();
    pieces.reserve(2 * n);
    double total = 0.0;
    auto add_line = [&](Vec3 from, Vec3 to) {
      const Vec3 d = to - from;
      const double len = norm(d);
      if (!(len > 0.0)) return;
      pieces.push_back({from, (1.0 / len) * d, {}, len, 0.0});
      total += len;
    };
    Vec3 cursor = points[0];
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Vec3 p = points[i];
      const Vec3 in = p - points[i - 1];
      const Vec3 outv = points[i + 1] - p;
      const double li = norm(in), lo = norm(outv);
      double c = 1.0, s = 0.0, turn = 0.0, perp_len = 0.0;  // cos, sin, turn angle
      Vec3 ua, ub, perp;
      if (li > 0.0 && lo > 0.0) {
        ua = (1.0 / li) * in;
        ub = (1.0 / lo) * outv;
        c = dot(ua, ub);
        s = norm(cross(ua, ub));
        turn = std::atan2(s, c);
        perp = ub - c * ua;
        perp_len = norm(perp);
        if (s <= 1e-12) perp_len = 0.0;
      }
      // Coincident points, a straight corner (turn ~0) or a reversal (turn
      // ~180 degrees): no arc, the polyline keeps the corner.
      if (!(perp_len > 0.0)) {
        add_line(cursor, p);
        cursor = p;
        continue;
      }
      const double d = 0.5 * std::min(li, lo);
      // tan(turn / 2) by the half-angle identities, each where it is exact.
      const double tan_half = c >= 0.0 ? s / (1.0 + c) : (1.0 - c) / s;
      const double radius = d / tan_half;
      const Vec3 t1 = p - d * ua;
      add_line(cursor, t1);
      pieces.push_back({t1, ua, (1.0 / perp_len) * perp, radius * turn, radius});
      total += radius * turn;
      cursor = p + d * ub;
    }
    add_line(cursor, points[n - 1]);

    if (pieces.empty() || !(total > 0.0)) {
      for (std::size_t j = 0; j < m; ++j) out.set(j, points[0]);
    } else {
      const double step = total / static_cast<double>(m - 1);
      std::size_t j = 1;   // next waypoint to place
      double start = 0.0;  // arc length at the start of pieces[k]
      for (std::size_t k = 0; k < pieces.size() && j + 1 < m; ++k) {
        const Piece& pc = pieces[k];
        const bool last = k + 1 == pieces.size();
        const double end = start + pc.len;
        if (pc.radius == 0.0) {
          for (; j + 1 < m; ++j) {
            const double sj = step * static_cast<double>(j);
            if (!last && sj > end) break;
            out.set(j, pc.a + std::clamp(sj - start, 0.0, pc.len) * pc.u);
          }
        } else {
          // Arc points relative to the arc start via the half angle h = t/2:
          // sin t = 2 sin h cos h and 1 - cos t = 2 sin^2 h, so large radii
          // (near-straight corners) lose no precision. Consecutive waypoints
          // advance h by step / (2 r): rotate (cos h, sin h) instead of
          // calling sin and cos for each.
          bool first = true;
          double sh = 0.0, ch = 1.0, sd = 0.0, cd = 1.0;
          for (; j + 1 < m; ++j) {
            const double sj = step * static_cast<double>(j);
            if (!last && sj > end) break;
            if (first) {
              const double h = 0.5 * std::clamp(sj - start, 0.0, pc.len) / pc.radius;
              const double hd = 0.5 * step / pc.radius;
              sh = std::sin(h);
              ch = std::cos(h);
              sd = std::sin(hd);
              cd = std::cos(hd);
              first = false;
            } else {
              const double s2 = sh * cd + ch * sd;
              ch = ch * cd - sh * sd;
              sh = s2;
            }
            out.set(j, pc.a + (2.0 * pc.radius * sh * ch) * pc.u + (2.0 * pc.radius * sh * sh) * pc.nrm);
          }
        }
        start = end;
      }
    }
    pin_endpoints(points, out);
  }
};

// No smoothing: the waypoints are the N points themselves (m = N), for cost
// models defined on the waypoints (SPSO, docs/spso.md).
class PolylineSmoother final : public Smoother {
 public:
  explicit PolylineSmoother(int n) : Smoother(n, n) {}
  SmootherKind kind() const override { return SmootherKind::Polyline; }
  void smooth(const Path3& points, Path3& out) const override {
    check_input(*this, points, out);
    out.x = points.x;
    out.y = points.y;
    out.z = points.z;
  }
};

}  // namespace

std::unique_ptr<Smoother> make_smoother(SmootherKind kind, int num_points, int m) {
  if (num_points < 2 || m < 2) {
    throw ConfigError("make_smoother(" + std::string(to_string(kind)) + "): need num_points >= 2 and m >= 2, got " +
                      std::to_string(num_points) + " and " + std::to_string(m));
  }
  switch (kind) {
    case SmootherKind::Bezier:
      return std::make_unique<BezierSmoother>(num_points, m);
    case SmootherKind::BSpline:
      return std::make_unique<BSplineSmoother>(num_points, m);
    case SmootherKind::Rts:
      return std::make_unique<RtsSmoother>(num_points, m);
    case SmootherKind::TangentCircle:
      return std::make_unique<TangentCircleSmoother>(num_points, m);
    case SmootherKind::Polyline:
      if (m != num_points)
        throw ConfigError("make_smoother(polyline): the waypoints are the points, so m must equal num_points (" +
                          std::to_string(num_points) + "), got " + std::to_string(m));
      return std::make_unique<PolylineSmoother>(num_points);
  }
  throw ConfigError("make_smoother: unknown smoother kind " + std::to_string(static_cast<int>(kind)) +
                    " (valid: 0 bezier, 1 bspline, 2 rts, 3 tangent-circle, 4 polyline)");
}

double reference_smooth_s(SmootherKind kind, int num_points, int m) {
  const double n = num_points, w = m;
  switch (kind) {
    case SmootherKind::Bezier:
    case SmootherKind::Rts:
      return 0.23e-9 * n * w;
    case SmootherKind::BSpline:
      // 3.2 ns fitted to planner runs (docs/speed.md "The evaluation's rates
      // fitted to planner runs"), less the 0.9 ns that the blocks of
      // waypoints took off in planner runs of the same evaluations
      // (docs/speed.md "The smoothers by blocks of waypoints").
      return 2.3e-9 * w;
    case SmootherKind::TangentCircle:
      // A part per call and one per waypoint, fitted (docs/speed.md "The
      // tangent-circle curve's part per call": with 18.6 ns per waypoint alone
      // its planners with few control points ran over their model time,
      // those with many under it).
      return 358e-9 + 17.8e-9 * w;
    case SmootherKind::Polyline:
      return 0;
  }
  return 0;
}

std::string_view to_string(SmootherKind k) {
  switch (k) {
    case SmootherKind::Bezier:
      return "bezier";
    case SmootherKind::BSpline:
      return "bspline";
    case SmootherKind::Rts:
      return "rts";
    case SmootherKind::TangentCircle:
      return "tangent-circle";
    case SmootherKind::Polyline:
      return "polyline";
  }
  return "unknown";
}

std::shared_ptr<const Smoother> shared_smoother(SmootherKind kind, int num_points, int m) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, int>, std::shared_ptr<const Smoother>> cache;
  const auto key = std::make_tuple(static_cast<int>(kind), num_points, m);
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  std::shared_ptr<const Smoother> s = make_smoother(kind, num_points, m);
  cache.emplace(key, s);
  return s;
}

}  // namespace evoprog
