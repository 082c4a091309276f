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
