#pragma once
// Portable seeded draws and hashes: the same numbers on every platform and standard library
// (std's distributions are not), so a seed names one demo, one scene, one state hash.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace anyact::core {

// SplitMix64: advances *state and returns the next 64 random bits.
inline uint64_t SplitMix(uint64_t* state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [lo, hi).
inline double Uniform(uint64_t* state, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(SplitMix(state) >> 11) * 0x1.0p-53;
}

constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ULL;

// FNV-1a over raw bytes, chained through h.
inline uint64_t Fnv(const void* bytes, size_t n, uint64_t h = kFnvOffset) {
  const auto* p = static_cast<const unsigned char*>(bytes);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  return h;
}
inline uint64_t Fnv(std::string_view s, uint64_t h = kFnvOffset) {
  return Fnv(s.data(), s.size(), h);
}

}  // namespace anyact::core
