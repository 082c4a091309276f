#pragma once
// Steady planning times on a machine that takes memory back (docs/speed.md,
// "The deadline"). A planner run allocates its populations and frees them at
// the end; by default glibc returns the freed top of the heap to the kernel,
// and the next run faults the same pages in again. In a VM that hands free
// pages back to its host (here: a Firecracker guest) those faults cost a few
// milliseconds per run, the 1 % tail of `plan --deadline 20ms`.
namespace evoprog {

/// Keeps memory freed by one planner run for the next: glibc's heap is no
/// longer trimmed (M_TRIM_THRESHOLD 1 GiB, M_TOP_PAD 64 MiB) and blocks up to
/// 32 MiB come from the heap, not from fresh mmap()s (M_MMAP_THRESHOLD). For
/// the whole process: call it once at start in a program that plans again
/// and again (the CLI does). Returns false where it does nothing (not glibc).
bool keep_freed_memory();

}  // namespace evoprog
