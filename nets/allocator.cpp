#include "nets/allocator.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sp::nets {

void tune_allocator_for_tensors() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);  // glibc's maximum: blocks below come from the heap
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);  // keep freed heap memory for the next step
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);           // grow the heap in large steps
#endif
}

}  // namespace sp::nets
