#include "core/allocator.h"

#include <malloc.h>

namespace anyact::core {

void KeepFreedMemory() {
  constexpr int kOneGiB = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, kOneGiB);  // large blocks from the heap, reused on the next step
  mallopt(M_TRIM_THRESHOLD, kOneGiB);  // and not trimmed back to the kernel after each free
}

}  // namespace anyact::core
