#pragma once
// Process-wide allocator settings, applied once at the start of main.

namespace anyact::core {

// glibc hands each freed tensor above its mmap threshold back to the kernel, so every training
// step page-faults its activations in again (measured: 3x the step time of `train bc`, half of
// it in the kernel). Keep freed memory in the heap instead: the process's peak stays resident.
void KeepFreedMemory();

}  // namespace anyact::core
