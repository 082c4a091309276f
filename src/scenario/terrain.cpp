#include "evoprog/scenario/terrain.hpp"

#include <utility>

#include "../core/vector_clones.hpp"

namespace evoprog {
namespace {

// Terrain::height at n points: the same expressions, with the triangle's third
// corner chosen by index, so that the loop vectorises (gathers under AVX2).
EVOPROG_VECTOR_CLONES void heights_pass(const double* __restrict xs, const double* __restrict ys, int n, double x0,
                                        double y0, double inv_s, int cols, int rows, const double* __restrict h,
                                        double* __restrict out) {
  const long c = cols;
  for (int k = 0; k < n; ++k) {
    const double u = (xs[k] - x0) * inv_s;
    const double v = (ys[k] - y0) * inv_s;
    const double ui = u > 0 ? (u < cols - 2 ? u : cols - 2) : 0.0;
    const double vi = v > 0 ? (v < rows - 2 ? v : rows - 2) : 0.0;
    const int i = static_cast<int>(ui), j = static_cast<int>(vi);
    const double fu = u - i, fv = v - j;
    const long b = static_cast<long>(j) * c + i;
    const bool lower = fu >= fv;
    const double a = lower ? fu : fv, d = lower ? fv : fu;
    const double h00 = h[b], h11 = h[b + c + 1], hc = h[lower ? b + 1 : b + c];
    out[k] = h00 + a * (hc - h00) + d * (h11 - hc);
  }
}

}  // namespace

Terrain::Terrain(double x0, double y0, double spacing, int cols, int rows, std::vector<double> heights)
    : x0_(x0), y0_(y0), s_(spacing), inv_s_(1.0 / spacing), cols_(cols), rows_(rows), h_(std::move(heights)) {
  if (!h_.empty()) {
    auto [lo, hi] = std::minmax_element(h_.begin(), h_.end());
    min_h_ = *lo;
    max_h_ = *hi;
  }
}

void Terrain::heights_at(const double* xs, const double* ys, int n, double* out) const {
  heights_pass(xs, ys, n, x0_, y0_, inv_s_, cols_, rows_, h_.data(), out);
}

}  // namespace evoprog
