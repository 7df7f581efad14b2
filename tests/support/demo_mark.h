#pragma once
// A mark written into one demo of a dataset between two runs: a demo that still carries it after
// a resume was kept, not regenerated (a deterministic expert regenerates identical demos, so equal
// contents cannot tell a resume from an overwrite).

#include <string>

#include "learning/datasets/hdf5_io.h"

namespace anyact::testing {

inline constexpr char kDemoMark[] = "test_mark";

// Sets the string attribute kDemoMark of the `index`-th demo (in the layout's order) of `file`.
inline void MarkDemo(const std::string& file, int index, const std::string& mark) {
  namespace h = learning::hdf5;
  h::Handle f = h::OpenFile(file, H5F_ACC_RDWR);
  h::Handle data = h::OpenData(f.get(), file);
  const auto demos = h::ListDemos(data.get(), file);
  h::Handle g = h::Own(H5Gopen2(data.get(), demos.at(index).second.c_str(), H5P_DEFAULT), file);
  h::WriteString(g.get(), kDemoMark, mark, file);
}

}  // namespace anyact::testing
