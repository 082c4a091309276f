// keep_freed_memory() (include/evoprog/core/memory.hpp): on glibc it must
// return true and change how the heap behaves. Until 2026-12-22 it returned
// false and did nothing, because memory.cpp tested __GLIBC__ before any libc
// header had defined it (docs/speed.md "keep_freed_memory() did nothing").
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "evoprog/core/memory.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

TEST(Memory, KeepFreedMemoryKeepsABlockOfMegabytesInTheHeap) {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  ASSERT_TRUE(evoprog::keep_freed_memory());
  // 8 MiB: above glibc's default mmap threshold (128 KiB, at most 32 MiB as
  // it adapts), below the 32 MiB that keep_freed_memory sets. It must come
  // from the heap, not from a fresh mmap(), and stay there once freed.
  constexpr std::size_t kBlock = 8u << 20;
  const struct mallinfo2 before = mallinfo2();
  auto* p = static_cast<char*>(std::malloc(kBlock));
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, kBlock);
  const struct mallinfo2 during = mallinfo2();
  EXPECT_EQ(during.hblkhd, before.hblkhd) << "the block was mmap()ed";
  std::free(p);
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.arena, during.arena) << "the heap was trimmed after the free";
#else
  GTEST_SKIP() << "keep_freed_memory() sets glibc's malloc options only";
#endif
}

}  // namespace
