#pragma once
// Array passes compiled three times, for AVX-512 (x86-64-v4), for AVX2 and for
// the x86-64 baseline; the loader picks one per machine (GCC function
// multi-versioning). All give bit-identical results: the passes are
// element-wise or sum in fixed lanes, with no reassociation and no contraction
// into FMA (-ffp-contract=off, src/CMakeLists.txt). tests/codepaths checks it.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(EVOPROG_NO_CLONES)
#define EVOPROG_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define EVOPROG_VECTOR_CLONES
#endif

namespace evoprog {

/// Eight doubles as one value (the GCC and Clang vector extension): each
/// code path lowers its operations element-wise to its own registers (one
/// AVX-512, two AVX2 or four SSE2 registers), so they give the same bits on
/// every path. Used for blocks of 8 waypoints.
inline constexpr int kLanes = 8;
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));

/// v = p[0..kLanes) (any alignment). An out-parameter: a function that
/// returned Lanes would pass them differently with and without AVX-512.
inline void load_lanes(Lanes& v, const double* p) { __builtin_memcpy(&v, p, sizeof v); }

}  // namespace evoprog
