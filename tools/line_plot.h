#pragma once
// Line plots as PNG (OpenCV drawing, no plotting library on Debian's C++ side): panels stacked
// vertically, each with its own y axis (linear or log), x ticks, and a legend.
//
//   WritePlot("losses.png", {{"loss (log)", true, {{"recon", steps, recon}}},
//                            {"codes in use", false, {{"TI", steps, used}}}});

#include <string>
#include <vector>

namespace anyact::tools {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

struct Panel {
  std::string title;
  bool log_y = false;  // non-positive values are left out of a log panel
  std::vector<Series> series;
};

// Throws core::RuntimeError naming the path when it cannot be written.
void WritePlot(const std::string& path, const std::vector<Panel>& panels, int width = 900,
               int panel_height = 280);

// Columns of a CSV with a header row, by name; empty cells and non-numbers read as NaN.
std::vector<std::vector<double>> ReadCsvColumns(const std::string& path,
                                                const std::vector<std::string>& names);

}  // namespace anyact::tools
