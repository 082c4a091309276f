#include "evoprog/scenario/terrain.hpp"

#include <utility>

// Not for EVOPROG_VECTOR_CLONES (heights_pass has bodies of its own) but as the
// mark by which tests/codepaths builds this file once per instruction set.
#include "../core/vector_clones.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#endif

namespace evoprog {
namespace {

// Terrain::height at n points. Two bodies, both bit for bit Terrain::height
// (tests/codepaths compares them): a plain loop for the x86-64 baseline, and
// the pairs below for AVX2 and AVX-512. (GCC vectorises the plain loop for
// AVX-512 without gathers, one load and insert per corner, and leaves the
// last n mod 8 points to scalar code; on the Zen 5 that was 2-3 % slower in
// BM_GaRun than the pairs, and a body of AVX-512 gathers no faster.)

[[gnu::always_inline]] inline void heights_loop(const double* __restrict xs, const double* __restrict ys, int n,
                                                double x0, double y0, double inv_s, int cols, int rows,
                                                const double* __restrict h, double* __restrict out) {
  for (int k = 0; k < n; ++k) out[k] = Terrain::grid_height(xs[k], ys[k], x0, y0, inv_s, cols, rows, h);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
// AVX2 has no fast gather on the CPUs that lack AVX-512 (GCC emulates it with
// one scalar load per corner, three per point), nor is AVX-512's faster on
// the AMD CPUs we measured. A cell's corners come in two
// pairs, (h00, h10) in row j and (h01, h11) in row j + 1, so each point costs
// two 128-bit loads and the four points of a vector one transpose. Every
// step is grid_height's, in its order: clamp, truncate, the triangle chosen
// by fu >= fv, h00 + a·(hc - h00) + d·(h11 - hc).
[[gnu::target("avx2"), gnu::always_inline]] inline void heights_pairs(const double* __restrict xs,
                                                                      const double* __restrict ys, int n, double x0,
                                                                      double y0, double inv_s, int cols, int rows,
                                                                      const double* __restrict h,
                                                                      double* __restrict out) {
  const __m256d vx0 = _mm256_set1_pd(x0), vy0 = _mm256_set1_pd(y0), vinv = _mm256_set1_pd(inv_s);
  const __m256d zero = _mm256_setzero_pd(), umax = _mm256_set1_pd(cols - 2), vmax = _mm256_set1_pd(rows - 2);
  const __m256i vc = _mm256_set1_epi64x(cols);
  const long c = cols;
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d u = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(xs + k), vx0), vinv);
    const __m256d v = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(ys + k), vy0), vinv);
    // ui = u > 0 ? (u < cols - 2 ? u : cols - 2) : 0 (ordered compares: NaN gives 0, as in grid_height).
    const __m256d ui = _mm256_blendv_pd(zero, _mm256_blendv_pd(umax, u, _mm256_cmp_pd(u, umax, _CMP_LT_OQ)),
                                        _mm256_cmp_pd(u, zero, _CMP_GT_OQ));
    const __m256d vi = _mm256_blendv_pd(zero, _mm256_blendv_pd(vmax, v, _mm256_cmp_pd(v, vmax, _CMP_LT_OQ)),
                                        _mm256_cmp_pd(v, zero, _CMP_GT_OQ));
    const __m128i i = _mm256_cvttpd_epi32(ui), j = _mm256_cvttpd_epi32(vi);
    const __m256d fu = _mm256_sub_pd(u, _mm256_cvtepi32_pd(i)), fv = _mm256_sub_pd(v, _mm256_cvtepi32_pd(j));
    // b = j·cols + i in 64 bits (i, j >= 0 and below 2^31).
    const __m256i b = _mm256_add_epi64(_mm256_mul_epu32(_mm256_cvtepi32_epi64(j), vc), _mm256_cvtepi32_epi64(i));
    alignas(32) long long idx[4];
    _mm256_store_si256(reinterpret_cast<__m256i*>(idx), b);
    // P = (h00, h10) of points 0 and 2, Q = the same of points 1 and 3; R, S the row above.
    const __m256d P = _mm256_loadu2_m128d(h + idx[2], h + idx[0]);
    const __m256d Q = _mm256_loadu2_m128d(h + idx[3], h + idx[1]);
    const __m256d R = _mm256_loadu2_m128d(h + idx[2] + c, h + idx[0] + c);
    const __m256d S = _mm256_loadu2_m128d(h + idx[3] + c, h + idx[1] + c);
    const __m256d h00 = _mm256_unpacklo_pd(P, Q), h10 = _mm256_unpackhi_pd(P, Q);
    const __m256d h01 = _mm256_unpacklo_pd(R, S), h11 = _mm256_unpackhi_pd(R, S);
    const __m256d lower = _mm256_cmp_pd(fu, fv, _CMP_GE_OQ);
    const __m256d a = _mm256_blendv_pd(fv, fu, lower), d = _mm256_blendv_pd(fu, fv, lower);
    const __m256d hc = _mm256_blendv_pd(h01, h10, lower);
    const __m256d r = _mm256_add_pd(_mm256_add_pd(h00, _mm256_mul_pd(a, _mm256_sub_pd(hc, h00))),
                                    _mm256_mul_pd(d, _mm256_sub_pd(h11, hc)));
    _mm256_storeu_pd(out + k, r);
  }
  for (; k < n; ++k) out[k] = Terrain::grid_height(xs[k], ys[k], x0, y0, inv_s, cols, rows, h);
}
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(EVOPROG_NO_CLONES)
// Function multi-versioning: the baseline loop, and the pairs for every CPU with AVX2 (AVX-512 ones too).
[[gnu::target("default")]] void heights_pass(const double* __restrict xs, const double* __restrict ys, int n, double x0,
                                             double y0, double inv_s, int cols, int rows, const double* __restrict h,
                                             double* __restrict out) {
  heights_loop(xs, ys, n, x0, y0, inv_s, cols, rows, h, out);
}
[[gnu::target("avx2")]] void heights_pass(const double* __restrict xs, const double* __restrict ys, int n, double x0,
                                          double y0, double inv_s, int cols, int rows, const double* __restrict h,
                                          double* __restrict out) {
  heights_pairs(xs, ys, n, x0, y0, inv_s, cols, rows, h, out);
}
#else
// One body, for the instruction set the file is compiled for (tests/codepaths
// builds it for each).
void heights_pass(const double* __restrict xs, const double* __restrict ys, int n, double x0, double y0, double inv_s,
                  int cols, int rows, const double* __restrict h, double* __restrict out) {
#if defined(__AVX2__) && defined(__GNUC__) && !defined(__clang__)
  heights_pairs(xs, ys, n, x0, y0, inv_s, cols, rows, h, out);
#else
  heights_loop(xs, ys, n, x0, y0, inv_s, cols, rows, h, out);
#endif
}
#endif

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
