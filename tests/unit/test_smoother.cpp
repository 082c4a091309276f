// Tests of the four smoothers of paper section III.B (src/path/smoother.cpp):
// the common contract (size, exact ends, finiteness, determinism) and the
// property each construction promises (convex hull, known values, following
// the points, fillet geometry, uniform arc-length spacing).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "evoprog/core/error.hpp"
#include "evoprog/path/path.hpp"
#include "evoprog/path/smoother.hpp"

namespace evoprog {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr std::array<SmootherKind, 4> kAllKinds{SmootherKind::Bezier, SmootherKind::BSpline, SmootherKind::Rts,
                                                SmootherKind::TangentCircle};

Path3 from_list(const std::vector<Vec3>& v) {
  Path3 p;
  for (const Vec3& q : v) p.push_back(q);
  return p;
}

// Deterministic irregular 3-D control polygon, progressing along x.
Path3 wiggly_points(int n) {
  Path3 p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    p.set(static_cast<std::size_t>(i), {100.0 * t + 20.0 * std::sin(1.7 * t), 50.0 * std::cos(2.3 * t) + 10.0 * t,
                                        300.0 + 40.0 * std::sin(0.9 * t)});
  }
  return p;
}

// Zig-zag in the xy plane: x = i, y = +-1.
Path3 zigzag(int n) {
  Path3 p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p.set(static_cast<std::size_t>(i), {static_cast<double>(i), i % 2 ? 1.0 : -1.0, 0.0});
  return p;
}

Path3 run(SmootherKind kind, const Path3& points, int m) {
  const auto s = make_smoother(kind, static_cast<int>(points.size()), m);
  Path3 out;
  s->smooth(points, out);
  return out;
}

bool all_finite(const Path3& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.z[i])) return false;
  }
  return true;
}

void expect_endpoints_exact(const Path3& points, const Path3& out) {
  const std::size_t n = points.size(), m = out.size();
  EXPECT_EQ(out[0], points[0]);
  EXPECT_EQ(out[m - 1], points[n - 1]);
}

struct Box {
  Vec3 lo, hi;
};

Box bounding_box(const Path3& p) {
  Box b{p[0], p[0]};
  for (std::size_t i = 1; i < p.size(); ++i) {
    b.lo = {std::min(b.lo.x, p.x[i]), std::min(b.lo.y, p.y[i]), std::min(b.lo.z, p.z[i])};
    b.hi = {std::max(b.hi.x, p.x[i]), std::max(b.hi.y, p.y[i]), std::max(b.hi.z, p.z[i])};
  }
  return b;
}

void expect_inside_box(const Path3& points, const Path3& out, double tol) {
  const Box b = bounding_box(points);
  for (std::size_t j = 0; j < out.size(); ++j) {
    EXPECT_GE(out.x[j], b.lo.x - tol) << "waypoint " << j;
    EXPECT_LE(out.x[j], b.hi.x + tol) << "waypoint " << j;
    EXPECT_GE(out.y[j], b.lo.y - tol) << "waypoint " << j;
    EXPECT_LE(out.y[j], b.hi.y + tol) << "waypoint " << j;
    EXPECT_GE(out.z[j], b.lo.z - tol) << "waypoint " << j;
    EXPECT_LE(out.z[j], b.hi.z + tol) << "waypoint " << j;
  }
}

// Largest distance from a control point to its nearest waypoint.
double max_nearest_error(const Path3& points, const Path3& out) {
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = kInf;
    for (std::size_t j = 0; j < out.size(); ++j) best = std::min(best, distance(points[i], out[j]));
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(SmootherFactory, NamesKindsAndSizes) {
  EXPECT_EQ(to_string(SmootherKind::Bezier), "bezier");
  EXPECT_EQ(to_string(SmootherKind::BSpline), "bspline");
  EXPECT_EQ(to_string(SmootherKind::Rts), "rts");
  EXPECT_EQ(to_string(SmootherKind::TangentCircle), "tangent-circle");
  for (SmootherKind k : kAllKinds) {
    const auto s = make_smoother(k, 7, 33);
    EXPECT_EQ(s->kind(), k);
    EXPECT_EQ(s->num_points(), 7);
    EXPECT_EQ(s->num_waypoints(), 33);
  }
}

TEST(SmootherFactory, RejectsBadSizes) {
  for (SmootherKind k : kAllKinds) {
    EXPECT_THROW(make_smoother(k, 1, 10), ConfigError);
    EXPECT_THROW(make_smoother(k, 5, 1), ConfigError);
    EXPECT_THROW(make_smoother(k, 0, 0), ConfigError);
  }
  EXPECT_THROW(make_smoother(static_cast<SmootherKind>(7), 5, 10), ConfigError);
}

TEST(SmootherFactory, RejectsWrongPointCountAndAliasing) {
  for (SmootherKind k : kAllKinds) {
    const auto s = make_smoother(k, 5, 10);
    Path3 out;
    EXPECT_THROW(s->smooth(wiggly_points(4), out), InputError) << to_string(k);
    Path3 p = wiggly_points(5);
    p.z.pop_back();
    EXPECT_THROW(s->smooth(p, out), InputError) << to_string(k);
    Path3 same = wiggly_points(5);
    EXPECT_THROW(s->smooth(same, same), InputError) << to_string(k);
  }
}

// The contract shared by all kinds, over a grid of (kind, N, m).
class SmootherContract : public ::testing::TestWithParam<std::tuple<SmootherKind, int, int>> {};

TEST_P(SmootherContract, SizeEndpointsFiniteDeterministic) {
  const auto [kind, n, m] = GetParam();
  const Path3 points = wiggly_points(n);
  const auto s = make_smoother(kind, n, m);
  Path3 out;
  s->smooth(points, out);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(m));
  ASSERT_EQ(out.y.size(), static_cast<std::size_t>(m));
  ASSERT_EQ(out.z.size(), static_cast<std::size_t>(m));
  expect_endpoints_exact(points, out);
  EXPECT_TRUE(all_finite(out));

  // Same input, same output: again with the same instance (reusing a sized
  // buffer, which must keep its storage) and with a fresh instance.
  const double* data_x = out.x.data();
  const double* data_y = out.y.data();
  const double* data_z = out.z.data();
  const Path3 first = out;
  s->smooth(points, out);
  EXPECT_EQ(out.x.data(), data_x);
  EXPECT_EQ(out.y.data(), data_y);
  EXPECT_EQ(out.z.data(), data_z);
  EXPECT_EQ(out.x, first.x);
  EXPECT_EQ(out.y, first.y);
  EXPECT_EQ(out.z, first.z);
  const Path3 fresh = run(kind, points, m);
  EXPECT_EQ(fresh.x, first.x);
  EXPECT_EQ(fresh.y, first.y);
  EXPECT_EQ(fresh.z, first.z);

  // A buffer of the wrong size is resized.
  Path3 big(static_cast<std::size_t>(m) + 5);
  s->smooth(points, big);
  EXPECT_EQ(big.size(), static_cast<std::size_t>(m));
  EXPECT_EQ(big.x, first.x);
}

INSTANTIATE_TEST_SUITE_P(Smoother, SmootherContract,
                         ::testing::Combine(::testing::ValuesIn(kAllKinds), ::testing::Values(2, 3, 4, 5, 16, 64),
                                            ::testing::Values(2, 3, 8, 70, 257)),
                         [](const auto& tp) {
                           std::string name(to_string(std::get<0>(tp.param)));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name + "_N" + std::to_string(std::get<1>(tp.param)) + "_m" +
                                  std::to_string(std::get<2>(tp.param));
                         });

TEST(SmootherHull, BezierAndBSplineStayInBoundingBox) {
  for (SmootherKind k : {SmootherKind::Bezier, SmootherKind::BSpline}) {
    for (int n : {2, 3, 4, 5, 9, 16, 50, 200}) {
      for (int m : {2, 7, 70, 301}) {
        const Path3 points = wiggly_points(n);
        const Path3 out = run(k, points, m);
        SCOPED_TRACE(std::string(to_string(k)) + " N=" + std::to_string(n) + " m=" + std::to_string(m));
        EXPECT_TRUE(all_finite(out));
        expect_inside_box(points, out, 1e-9);
      }
    }
  }
}

TEST(SmootherHull, BezierOfHighDegreeIsStable) {
  // N = 200: binomials up to C(199, 99) ~ 1e59 never appear explicitly.
  const Path3 points = zigzag(200);
  const Path3 out = run(SmootherKind::Bezier, points, 101);
  EXPECT_TRUE(all_finite(out));
  // A symmetric zig-zag of even length: the middle waypoint (u = 1/2) sits on
  // y = 0 by symmetry, and x = 199/2.
  EXPECT_NEAR(out.x[50], 99.5, 1e-9);
  EXPECT_NEAR(out.y[50], 0.0, 1e-9);
}

TEST(SmootherCollinear, CollinearInputGivesCollinearMonotoneOutput) {
  const Vec3 origin{10.0, -5.0, 200.0};
  const Vec3 dir{0.6, 0.0, 0.8};  // unit
  const std::vector<double> t{0.0, 1.0, 2.5, 3.0, 5.0, 6.2, 7.0, 9.0};
  for (SmootherKind k : kAllKinds) {
    for (std::size_t n : {std::size_t{2}, std::size_t{3}, std::size_t{5}, t.size()}) {
      Path3 points;
      for (std::size_t i = 0; i < n; ++i)
        points.push_back(origin + t[i * (t.size() - 1) / std::max<std::size_t>(n - 1, 1)] * dir);
      for (int m : {2, 9, 70}) {
        SCOPED_TRACE(std::string(to_string(k)) + " N=" + std::to_string(n) + " m=" + std::to_string(m));
        const Path3 out = run(k, points, m);
        double prev = -kInf;
        for (std::size_t j = 0; j < out.size(); ++j) {
          const Vec3 d = out[j] - origin;
          const double along = dot(d, dir);
          EXPECT_LT(norm(d - along * dir), 1e-9) << "waypoint " << j;
          EXPECT_GE(along, prev - 1e-9) << "waypoint " << j;
          prev = along;
        }
      }
    }
  }
}

TEST(SmootherDegenerate, CoincidentReversedAndShortInputsStayFinite) {
  const std::vector<Path3> inputs{
      from_list({{1, 2, 3}, {1, 2, 3}}),                                              // N = 2, coincident
      from_list({{0, 0, 0}, {5, 1, 2}}),                                              // N = 2
      from_list({{0, 0, 0}, {4, 4, 0}, {8, 0, 0}}),                                   // N = 3
      from_list({{0, 0, 0}, {10, 0, 0}, {0, 0, 0}}),                                  // 180 degree reversal
      from_list({{0, 0, 0}, {10, 0, 0}, {0, 0, 0}, {10, 0, 0}}),                      // two reversals
      from_list({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}),             // all coincident
      from_list({{0, 0, 0}, {3, 0, 0}, {3, 0, 0}, {3, 4, 0}, {3, 4, 0}, {9, 4, 1}}),  // repeated points
      from_list({{0, 0, 0}, {1, 1e-13, 0}, {2, 0, 0}}),                               // almost straight
      from_list({{0, 0, 0}, {1, 0, 0}, {0, 1e-13, 0}}),                               // almost reversed
  };
  for (SmootherKind k : kAllKinds) {
    for (std::size_t c = 0; c < inputs.size(); ++c) {
      for (int m : {2, 3, 20, 71}) {
        SCOPED_TRACE(std::string(to_string(k)) + " case " + std::to_string(c) + " m=" + std::to_string(m));
        const Path3 out = run(k, inputs[c], m);
        ASSERT_EQ(out.size(), static_cast<std::size_t>(m));
        EXPECT_TRUE(all_finite(out));
        expect_endpoints_exact(inputs[c], out);
      }
    }
  }
  // All points equal: every waypoint is that point.
  for (SmootherKind k : kAllKinds) {
    const Path3 out = run(k, inputs[5], 9);
    for (std::size_t j = 0; j < out.size(); ++j) EXPECT_LT(norm(out[j]), 1e-12) << to_string(k);
  }
}

TEST(SmootherBezier, ThreePointsMidpoint) {
  // Quadratic Bezier at u = 1/2: (P0 + 2 P1 + P2) / 4.
  const Path3 points = from_list({{0, 0, 0}, {4, 8, 2}, {8, 0, 6}});
  const Path3 out = run(SmootherKind::Bezier, points, 3);
  EXPECT_NEAR(out.x[1], 4.0, 1e-12);
  EXPECT_NEAR(out.y[1], 4.0, 1e-12);
  EXPECT_NEAR(out.z[1], 2.5, 1e-12);
}

TEST(SmootherBSpline, FourPointsKnownValues) {
  // With N = 4 the clamped cubic B-spline has knots (0,0,0,0,1,1,1,1) and no
  // interior knot: it is the cubic Bezier. By hand, at u = 1/3 the basis is
  // ((2/3)^3, 3 (1/3)(2/3)^2, 3 (1/3)^2 (2/3), (1/3)^3) = (8, 12, 6, 1) / 27;
  // with P = (0,0,0), (3,9,0), (6,9,3), (9,0,27):
  // x = (0 + 36 + 36 + 9) / 27 = 3, y = (0 + 108 + 54 + 0) / 27 = 6,
  // z = (0 + 0 + 18 + 27) / 27 = 5/3.
  const Path3 points = from_list({{0, 0, 0}, {3, 9, 0}, {6, 9, 3}, {9, 0, 27}});
  const Path3 out = run(SmootherKind::BSpline, points, 4);  // u = 0, 1/3, 2/3, 1
  EXPECT_NEAR(out.x[1], 3.0, 1e-12);
  EXPECT_NEAR(out.y[1], 6.0, 1e-12);
  EXPECT_NEAR(out.z[1], 5.0 / 3.0, 1e-12);
  // At u = 2/3, by symmetry of the basis: (1, 6, 12, 8) / 27.
  EXPECT_NEAR(out.x[2], (0 + 18 + 72 + 72) / 27.0, 1e-12);
  EXPECT_NEAR(out.y[2], (0 + 54 + 108 + 0) / 27.0, 1e-12);
  EXPECT_NEAR(out.z[2], (0 + 0 + 36 + 216) / 27.0, 1e-12);
}

TEST(SmootherBSpline, FivePointsInteriorKnot) {
  // N = 5: knots (0,0,0,0,1/2,1,1,1,1). Cox-de Boor at u = 1/2 (span [1/2,1)):
  // degree 1: N_{3,1} = 1; degree 2: N_{2,2} = N_{3,2} = 1/2;
  // degree 3: N_{1,3} = 1/4, N_{2,3} = 1/2, N_{3,3} = 1/4, so C(1/2) = (P1 + 2 P2 + P3) / 4.
  const Path3 points = from_list({{0, 0, 0}, {1, 4, 0}, {2, 0, 8}, {3, 4, 0}, {4, 0, 0}});
  const Path3 out = run(SmootherKind::BSpline, points, 3);
  EXPECT_NEAR(out.x[1], 2.0, 1e-12);
  EXPECT_NEAR(out.y[1], 2.0, 1e-12);
  EXPECT_NEAR(out.z[1], 4.0, 1e-12);
}

TEST(SmootherBSpline, LocalSupport) {
  // Moving one control point changes only waypoints within two knot spans.
  const int n = 12, m = 111;
  Path3 points = wiggly_points(n);
  const Path3 before = run(SmootherKind::BSpline, points, m);
  points.y[6] += 100.0;
  const Path3 after = run(SmootherKind::BSpline, points, m);
  // Basis function 6 is supported on [t_6, t_10] = [3/9, 7/9].
  for (int j = 0; j < m; ++j) {
    const double u = static_cast<double>(j) / (m - 1);
    if (u < 3.0 / 9.0 - 1e-9 || u > 7.0 / 9.0 + 1e-9) {
      EXPECT_EQ(after.y[j], before.y[j]) << "u=" << u;
    }
  }
}

// Bezier, B-spline and RTS are linear maps: a unit point gives its column of
// weights, the weights of every waypoint sum to 1, and every waypoint of any
// input is the sum of weight times point in the order of the points, to the
// bit (terms of weight 0 add ±0, which leaves a non-zero sum as it is). Sizes
// on either side of the B-spline's blocks of 8 waypoints and of its runs.
TEST(SmootherLinear, EveryWaypointIsTheOrderedSumOfItsWeights) {
  for (SmootherKind kind : {SmootherKind::Bezier, SmootherKind::BSpline, SmootherKind::Rts})
    for (int n : {3, 4, 5, 7, 16, 41})
      for (int m : {2, 7, 8, 9, 17, 70, 257}) {
        const auto s = make_smoother(kind, n, m);
        std::vector<Path3> column(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) {
          Path3 unit(static_cast<std::size_t>(n));
          unit.x[i] = unit.y[i] = unit.z[i] = 1.0;
          column[i] = Path3(static_cast<std::size_t>(m));
          s->smooth(unit, column[i]);
        }
        const Path3 points = wiggly_points(n);
        Path3 out(static_cast<std::size_t>(m));
        s->smooth(points, out);
        for (int j = 0; j < m; ++j) {
          // The weights of a waypoint sum to 1 (each map reproduces a constant path).
          double sum = 0;
          for (int i = 0; i < n; ++i) sum += column[i].x[j];
          ASSERT_NEAR(sum, 1.0, 1e-12) << to_string(kind) << " n=" << n << " m=" << m << " j=" << j;
          double x = 0, y = 0, z = 0;
          for (int i = 0; i < n; ++i) {
            x += column[i].x[j] * points.x[i];
            y += column[i].y[j] * points.y[i];
            z += column[i].z[j] * points.z[i];
          }
          ASSERT_EQ(out.x[j], x) << to_string(kind) << " n=" << n << " m=" << m << " j=" << j;
          ASSERT_EQ(out.y[j], y) << to_string(kind) << " n=" << n << " m=" << m << " j=" << j;
          ASSERT_EQ(out.z[j], z) << to_string(kind) << " n=" << n << " m=" << m << " j=" << j;
        }
      }
}

// Batch least-squares solution of the RTS smoother's model, with an exactly
// diffuse initial velocity: minimises sum_k w_k' Q^-1 w_k + sum_i (p_{k_i} - z_i)^2 / r
// subject to p_0 = z_0, p_{m-1} = z_{N-1}, for one coordinate. `lambda` is the
// documented smoothing ratio r / (q h^3) (docs/smoothers.md).
std::vector<double> rts_reference(const std::vector<double>& z, int m, double lambda) {
  const int n = static_cast<int>(z.size());
  const int dim = 2 * m;
  const long double h = static_cast<long double>(m - 1) / (n - 1);
  const long double r = 1.0L, q = r / (static_cast<long double>(lambda) * h * h * h);
  // Q^-1 for Q = q [1/3 1/2; 1/2 1]: det = q^2 / 12.
  const long double qi11 = 12.0L / q, qi12 = -6.0L / q, qi22 = 4.0L / q;
  std::vector<long double> a(static_cast<std::size_t>(dim * dim), 0.0L), b(static_cast<std::size_t>(dim), 0.0L);
  auto at = [&](int i, int j) -> long double& { return a[static_cast<std::size_t>(i * dim + j)]; };
  for (int k = 0; k + 1 < m; ++k) {
    // w = B x with x = (p_k, v_k, p_{k+1}, v_{k+1}), B = [-1 -1 1 0; 0 -1 0 1].
    const long double bm[2][4] = {{-1, -1, 1, 0}, {0, -1, 0, 1}};
    const long double qi[2][2] = {{qi11, qi12}, {qi12, qi22}};
    const int idx[4] = {2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3};
    for (int u = 0; u < 4; ++u)
      for (int v = 0; v < 4; ++v) {
        long double s = 0;
        for (int e = 0; e < 2; ++e)
          for (int f = 0; f < 2; ++f) s += bm[e][u] * qi[e][f] * bm[f][v];
        at(idx[u], idx[v]) += s;
      }
  }
  for (int i = 1; i + 1 < n; ++i) {
    const int k = static_cast<int>(std::lround(static_cast<double>(i) * (m - 1) / (n - 1)));
    at(2 * k, 2 * k) += 1.0L / r;
    b[static_cast<std::size_t>(2 * k)] += z[static_cast<std::size_t>(i)] / r;
  }
  for (int fixed : {0, 2 * (m - 1)}) {
    for (int j = 0; j < dim; ++j) at(fixed, j) = 0.0L;
    at(fixed, fixed) = 1.0L;
    b[static_cast<std::size_t>(fixed)] = fixed == 0 ? z.front() : z.back();
  }
  // Gaussian elimination with partial pivoting.
  for (int c = 0; c < dim; ++c) {
    int piv = c;
    for (int i = c + 1; i < dim; ++i)
      if (std::fabs(at(i, c)) > std::fabs(at(piv, c))) piv = i;
    for (int j = 0; j < dim; ++j) std::swap(at(c, j), at(piv, j));
    std::swap(b[static_cast<std::size_t>(c)], b[static_cast<std::size_t>(piv)]);
    for (int i = c + 1; i < dim; ++i) {
      const long double f = at(i, c) / at(c, c);
      if (f == 0.0L) continue;
      for (int j = c; j < dim; ++j) at(i, j) -= f * at(c, j);
      b[static_cast<std::size_t>(i)] -= f * b[static_cast<std::size_t>(c)];
    }
  }
  std::vector<long double> x(static_cast<std::size_t>(dim));
  for (int i = dim - 1; i >= 0; --i) {
    long double s = b[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < dim; ++j) s -= at(i, j) * x[static_cast<std::size_t>(j)];
    x[static_cast<std::size_t>(i)] = s / at(i, i);
  }
  std::vector<double> p(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) p[static_cast<std::size_t>(k)] = static_cast<double>(x[static_cast<std::size_t>(2 * k)]);
  return p;
}

TEST(SmootherRts, MatchesBatchLeastSquares) {
  constexpr double kLambda = 0.01;  // kRtsSmoothing in src/path/smoother.cpp
  for (auto [n, m] : std::vector<std::pair<int, int>>{{2, 9}, {3, 9}, {5, 30}, {16, 70}, {16, 8}, {7, 61}}) {
    const Path3 points = wiggly_points(n);
    const Path3 out = run(SmootherKind::Rts, points, m);
    const std::vector<double> ref_x = rts_reference(points.x, m, kLambda);
    const std::vector<double> ref_y = rts_reference(points.y, m, kLambda);
    const std::vector<double> ref_z = rts_reference(points.z, m, kLambda);
    for (int j = 0; j < m; ++j) {
      SCOPED_TRACE("N=" + std::to_string(n) + " m=" + std::to_string(m) + " j=" + std::to_string(j));
      EXPECT_NEAR(out.x[j], ref_x[j], 1e-6 * 1000);
      EXPECT_NEAR(out.y[j], ref_y[j], 1e-6 * 1000);
      EXPECT_NEAR(out.z[j], ref_z[j], 1e-6 * 1000);
    }
  }
}

TEST(SmootherRts, FollowsZigZagBetterThanBezier) {
  for (auto [n, m] : std::vector<std::pair<int, int>>{{8, 50}, {16, 70}, {30, 200}}) {
    const Path3 points = zigzag(n);
    const double e_rts = max_nearest_error(points, run(SmootherKind::Rts, points, m));
    const double e_bez = max_nearest_error(points, run(SmootherKind::Bezier, points, m));
    EXPECT_LT(e_rts, e_bez) << "N=" << n << " m=" << m;
    EXPECT_LT(e_rts, 0.5) << "N=" << n << " m=" << m;  // keeps most of the +-1 swing
  }
}

TEST(SmootherRts, UniformStraightInputIsReproduced) {
  // Points evenly spaced on a line, and the time steps k_i exact: the
  // white-noise-acceleration model's smoothed mean is that uniform motion.
  const int n = 6, m = 51;  // (m-1)/(N-1) = 10 steps per point
  Path3 points;
  for (int i = 0; i < n; ++i) points.push_back({3.0 * i, -2.0 * i, 100.0 + i});
  const Path3 out = run(SmootherKind::Rts, points, m);
  for (int j = 0; j < m; ++j) {
    const double t = 0.1 * j;
    EXPECT_NEAR(out.x[j], 3.0 * t, 1e-9);
    EXPECT_NEAR(out.y[j], -2.0 * t, 1e-9);
    EXPECT_NEAR(out.z[j], 100.0 + t, 1e-9);
  }
}

TEST(SmootherRts, ScaleAndTranslationEquivariant) {
  const Path3 points = wiggly_points(10);
  Path3 moved(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) moved.set(i, 1000.0 * points[i] + Vec3{5e4, -3e4, 7.0});
  const Path3 a = run(SmootherKind::Rts, points, 70);
  const Path3 b = run(SmootherKind::Rts, moved, 70);
  for (std::size_t j = 0; j < a.size(); ++j) {
    const Vec3 expect = 1000.0 * a[j] + Vec3{5e4, -3e4, 7.0};
    EXPECT_LT(distance(b[j], expect), 1e-3) << "waypoint " << j;
  }
}

TEST(SmootherRts, IndependentOfTheWaypointCount) {
  // The discrete white-noise-acceleration model is the exact sampling of the
  // continuous one, and q is scaled with the spacing: doubling m (with the
  // points on exact steps) gives the same curve at the common times.
  const Path3 points = wiggly_points(6);
  const Path3 coarse = run(SmootherKind::Rts, points, 26);  // 5 steps per point
  const Path3 fine = run(SmootherKind::Rts, points, 51);    // 10 steps per point
  for (std::size_t j = 0; j < coarse.size(); ++j) {
    EXPECT_LT(distance(coarse[j], fine[2 * j]), 1e-6) << "waypoint " << j;  // coordinates ~500
  }
}

TEST(SmootherThreads, SharedInstanceGivesTheSameResultInEveryThread) {
  for (SmootherKind k : kAllKinds) {
    const auto s = make_smoother(k, 16, 70);
    const Path3 points = wiggly_points(16);
    Path3 expect;
    s->smooth(points, expect);
    std::vector<Path3> got(4);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < got.size(); ++t) {
      threads.emplace_back([&, t] {
        for (int rep = 0; rep < 200; ++rep) s->smooth(points, got[t]);
      });
    }
    for (std::thread& th : threads) th.join();
    for (const Path3& g : got) {
      EXPECT_EQ(g.x, expect.x) << to_string(k);
      EXPECT_EQ(g.y, expect.y) << to_string(k);
      EXPECT_EQ(g.z, expect.z) << to_string(k);
    }
  }
}

TEST(SmootherTangentCircle, StaysInBoundingBox) {
  for (int n : {2, 3, 5, 16, 64}) {
    const Path3 points = wiggly_points(n);
    expect_inside_box(points, run(SmootherKind::TangentCircle, points, 70), 1e-9);
  }
}

TEST(SmootherTangentCircle, RightAngleFilletAndUniformSpacing) {
  // L-shape (0,0,0) -> (10,0,0) -> (10,10,0): legs 10, d = 5, turn 90 degrees,
  // so the fillet has radius d / tan(45 deg) = 5 and centre (5, 5, 0).
  const Path3 points = from_list({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}});
  const int m = 40;
  const Path3 out = run(SmootherKind::TangentCircle, points, m);
  int on_arc = 0;
  for (int j = 0; j < m; ++j) {
    EXPECT_NEAR(out.z[j], 0.0, 1e-12);
    if (out.x[j] > 5.0 + 1e-9 && out.y[j] < 5.0 - 1e-9) {
      ++on_arc;
      EXPECT_NEAR(distance(out[j], {5, 5, 0}), 5.0, 1e-9) << "waypoint " << j;
    } else {
      // On a straight leg.
      EXPECT_TRUE(std::fabs(out.y[j]) < 1e-9 || std::fabs(out.x[j] - 10.0) < 1e-9) << "waypoint " << j;
    }
  }
  EXPECT_GT(on_arc, 10);  // the arc is 5 pi / 2 of the total 10 + 5 pi / 2
  double lo = kInf, hi = 0.0;
  for (int j = 1; j < m; ++j) {
    const double d = distance(out[j], out[j - 1]);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_LT(hi / lo, 1.5);
  // Arc-length spacing: chords on the arc are only slightly shorter.
  const double step = (10.0 + 2.5 * std::numbers::pi) / (m - 1);
  EXPECT_NEAR(hi, step, 1e-9);
  EXPECT_GT(lo, 2.0 * 5.0 * std::sin(step / 10.0) - 1e-9);
}

TEST(SmootherTangentCircle, FilletInTiltedPlane) {
  // The same right angle in the plane spanned by e1 = (1,1,1)/sqrt3 and
  // e2 = (1,-1,0)/sqrt2: radius 5 about 5 e1 + 5 e2.
  const Vec3 e1 = (1.0 / std::sqrt(3.0)) * Vec3{1, 1, 1};
  const Vec3 e2 = (1.0 / std::sqrt(2.0)) * Vec3{1, -1, 0};
  const Vec3 o{100, 200, 300};
  const Path3 points = from_list({o, o + 10.0 * e1, o + 10.0 * e1 + 10.0 * e2});
  const Path3 out = run(SmootherKind::TangentCircle, points, 57);
  const Vec3 centre = o + 5.0 * e1 + 5.0 * e2;
  int on_arc = 0;
  for (std::size_t j = 0; j < out.size(); ++j) {
    const Vec3 d = out[j] - o;
    const double a = dot(d, e1), b = dot(d, e2);
    EXPECT_LT(norm(d - a * e1 - b * e2), 1e-9);  // stays in the plane of the legs
    if (a > 5.0 + 1e-9 && b < 5.0 - 1e-9 && b > 1e-9) {
      ++on_arc;
      EXPECT_NEAR(distance(out[j], centre), 5.0, 1e-9);
    }
  }
  EXPECT_GT(on_arc, 10);
}

TEST(SmootherTangentCircle, UnequalFilletsFromUnequalLegs) {
  // Legs 4 and 10 at a right angle: d = min(4, 10) / 2 = 2, so the arc runs from
  // (0, 0, 0) to (2, 2, 0) with radius 2 about (0, 2, 0).
  const Path3 points = from_list({{-2, 0, 0}, {2, 0, 0}, {2, 10, 0}, {12, 10, 0}});
  const Path3 out = run(SmootherKind::TangentCircle, points, 200);
  int on_arc = 0;
  for (std::size_t j = 0; j < out.size(); ++j) {
    if (out.x[j] > 0.0 + 1e-9 && out.x[j] < 2.0 - 1e-9 && out.y[j] > 1e-9 && out.y[j] < 2.0 - 1e-9) {
      ++on_arc;
      EXPECT_NEAR(distance(out[j], {0, 2, 0}), 2.0, 1e-9);
    }
  }
  EXPECT_GT(on_arc, 5);
}

TEST(SmootherTangentCircle, StraightInputIsEquallySpaced) {
  // Collinear points with uneven gaps: no fillets, waypoints evenly spaced.
  const Path3 points = from_list({{0, 0, 0}, {1, 2, 2}, {4, 8, 8}, {5, 10, 10}, {9, 18, 18}});
  const int m = 28;
  const Path3 out = run(SmootherKind::TangentCircle, points, m);
  const double step = 27.0 / (m - 1);  // total length 9 * 3
  for (int j = 0; j < m; ++j) {
    const double s = step * j / 3.0;
    EXPECT_NEAR(out.x[j], s, 1e-9);
    EXPECT_NEAR(out.y[j], 2.0 * s, 1e-9);
    EXPECT_NEAR(out.z[j], 2.0 * s, 1e-9);
  }
}

TEST(SmootherTangentCircle, ReversalKeepsTheCorner) {
  // 0 -> 10 -> 0 along x: no arc; the path goes out and back, and the middle
  // waypoint (half the length, 10) is the corner itself.
  const Path3 points = from_list({{0, 0, 0}, {10, 0, 0}, {0, 0, 0}});
  const Path3 out = run(SmootherKind::TangentCircle, points, 21);
  for (std::size_t j = 0; j < out.size(); ++j) {
    EXPECT_NEAR(out.x[j], j <= 10 ? static_cast<double>(j) : 20.0 - static_cast<double>(j), 1e-9);
    EXPECT_EQ(out.y[j], 0.0);
    EXPECT_EQ(out.z[j], 0.0);
  }
}

}  // namespace
}  // namespace evoprog
