// Process-wide allocator tuning for LibTorch on glibc.
//
// LibTorch's CPU allocator takes every activation and gradient buffer from malloc. glibc serves
// blocks above its mmap threshold with fresh mmap()s and returns them with munmap() on free,
// so every training step and every inference re-faults and re-zeroes its pages in the kernel:
// measured here, 2/3 of the CPU time was system time, training ran at 41 frames/s and batch-1
// SpeedNet inference took 6.8 ms. Keeping those blocks in the heap (a high mmap threshold, no
// trimming) gave 236 frames/s and 0.92 ms on the same machine (bench/nets, 1 thread).
//
// Call once at process start, before any tensor is allocated. Torch-free: safe to include
// from app/.
#pragma once

namespace sp::nets {

/// Raises glibc's mmap and trim thresholds so tensor buffers are reused, not re-mapped.
/// A no-op on other C libraries.
void tune_allocator_for_tensors();

}  // namespace sp::nets
