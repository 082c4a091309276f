#pragma once
// The ground: a regular height grid, piecewise planar between grid points
// (scenario format 1, "Between grid points": two triangles per cell split along
// the diagonal from corner (i, j) to corner (i+1, j+1); paper section II.A,
// "triangle interpolation among every three nearest points").
#include <algorithm>
#include <cmath>
#include <vector>

namespace evoprog {

/// A height grid; row j is y = y0 + j*s, column i is x = x0 + i*s.
/// Points outside the grid take the height of the nearest cell's plane (clamped
/// to the grid's border cell), the same rule as the plan checker.
class Terrain {
 public:
  Terrain() = default;
  /// heights.size() must be cols*rows, cols >= 2, rows >= 2, spacing > 0 (checked by the loader).
  Terrain(double x0, double y0, double spacing, int cols, int rows, std::vector<double> heights);

  /// Ground height at (x, y): the plane of the grid triangle holding the point.
  double height(double x, double y) const { return grid_height(x, y, x0_, y0_, inv_s_, cols_, rows_, h_.data()); }

  /// The height formula itself, on a bare grid (height() and heights_at()).
  static double grid_height(double x, double y, double x0, double y0, double inv_s, int cols, int rows,
                            const double* h) {
    const double u = (x - x0) * inv_s;
    const double v = (y - y0) * inv_s;
    // Cell index by truncation, clamped to the grid (u, v < 0 land in cell 0).
    // Clamped as doubles before the conversion, so that a far or NaN point stays defined.
    const double ui = u > 0 ? (u < cols - 2 ? u : cols - 2) : 0.0;
    const double vi = v > 0 ? (v < rows - 2 ? v : rows - 2) : 0.0;
    const int i = static_cast<int>(ui), j = static_cast<int>(vi);
    const double fu = u - i, fv = v - j;
    const long c = cols, b = static_cast<long>(j) * c + i;
    // Triangle (0,0),(1,0),(1,1) when fu >= fv, else (0,0),(0,1),(1,1); both
    // are h00 + a·(hc - h00) + b·(h11 - hc) with a = max, b = min and hc the
    // third corner, chosen by index, which keeps the lookup free of
    // unpredictable branches and lets heights_at() vectorise (gathers).
    const bool lower = fu >= fv;
    const double a = lower ? fu : fv, d = lower ? fv : fu;
    const double h00 = h[b], h11 = h[b + c + 1], hc = h[lower ? b + 1 : b + c];
    return h00 + a * (hc - h00) + d * (h11 - hc);
  }

  /// height(xs[k], ys[k]) into out[k] for k < n, bit for bit, in one
  /// vectorised pass (the cost model's ground under every waypoint).
  void heights_at(const double* xs, const double* ys, int n, double* out) const;

  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double spacing() const { return s_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double x_max() const { return x0_ + (cols_ - 1) * s_; }
  double y_max() const { return y0_ + (rows_ - 1) * s_; }
  double min_height() const { return min_h_; }
  double max_height() const { return max_h_; }
  /// Height at grid point (i, j).
  double at(int i, int j) const { return h_[static_cast<long>(j) * cols_ + i]; }
  const std::vector<double>& heights() const { return h_; }

 private:
  double x0_ = 0, y0_ = 0, s_ = 1, inv_s_ = 1;
  int cols_ = 0, rows_ = 0;
  std::vector<double> h_;
  double min_h_ = 0, max_h_ = 0;
};

}  // namespace evoprog
