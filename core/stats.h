#pragma once
// Order statistics for benchmarks: medians and tail percentiles of measured samples.

#include <algorithm>
#include <cmath>
#include <vector>

namespace anyact::core {

// The p-th percentile (0..100) by nearest rank; 0 for no samples. Sorts a copy.
inline double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

}  // namespace anyact::core
