#include "evoprog/scenario/terrain.hpp"

#include <utility>

#include "../core/vector_clones.hpp"

namespace evoprog {
namespace {

// Terrain::height at n points, in one loop that vectorises.
EVOPROG_VECTOR_CLONES void heights_pass(const double* __restrict xs, const double* __restrict ys, int n, double x0,
                                        double y0, double inv_s, int cols, int rows, const double* __restrict h,
                                        double* __restrict out) {
  for (int k = 0; k < n; ++k) out[k] = Terrain::grid_height(xs[k], ys[k], x0, y0, inv_s, cols, rows, h);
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
