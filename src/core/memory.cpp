#include "evoprog/core/memory.hpp"

// <cstdlib> brings <features.h>, which defines __GLIBC__: without a libc
// header before the test below, it was never true and the function did
// nothing (until 2026-12-22; docs/speed.md "keep_freed_memory() did nothing").
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace evoprog {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  // Each returns 1 on success. M_MMAP_THRESHOLD's largest value on a 64-bit
  // glibc is 32 MiB (DEFAULT_MMAP_THRESHOLD_MAX); setting it also stops glibc
  // from moving the threshold by itself.
  bool ok = mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1;
  ok = mallopt(M_TOP_PAD, 64 << 20) == 1 && ok;
  ok = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1 && ok;
  return ok;
#else
  return false;
#endif
}

}  // namespace evoprog
