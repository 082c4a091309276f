#pragma once
// Array passes compiled twice, for AVX2 and for the x86-64 baseline; the loader
// picks one per machine (GCC function multi-versioning). Both give bit-identical
// results: the passes are element-wise, with no reassociation and no
// contraction into FMA (-ffp-contract=off, src/CMakeLists.txt).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(EVOPROG_NO_CLONES)
#define EVOPROG_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define EVOPROG_VECTOR_CLONES
#endif
