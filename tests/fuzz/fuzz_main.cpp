// One libFuzzer target (tests/fuzz/README in docs/robustness.md): the reader is
// chosen at build time by EVOPROG_FUZZ_TARGET. A non-project exception aborts,
// so libFuzzer reports it like a crash.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "evoprog/core/memory.hpp"
#include "targets.hpp"

// As the CLI does at start: freed memory stays for the next input, instead of
// being faulted in again (most of the GeoTIFF reader's time under UBSan alone).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)evoprog::keep_freed_memory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)evoprog::fuzz::read_input(EVOPROG_FUZZ_TARGET, data, size);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evoprog fuzz: not the project's error: %s\n", e.what());
    std::abort();
  }
  return 0;
}
