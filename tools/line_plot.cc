#include "tools/line_plot.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace anyact::tools {
namespace {

const cv::Scalar kColours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127}};
constexpr int kLeft = 70, kRight = 20, kTop = 28, kBottom = 34;
constexpr double kFont = 0.42;

std::string Tick(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 100 && a < 1e6) return fmt::format("{:.0f}", v);  // steps: 1125, not 1.13e+03
  return a >= 1e6 || a < 1e-2 ? fmt::format("{:.0e}", v) : fmt::format("{:.3g}", v);
}

// Round positions (1, 2 or 5 times a power of ten apart) for about `n` ticks over [lo, hi].
std::vector<double> NiceTicks(double lo, double hi, int n) {
  const double raw = (hi - lo) / std::max(n, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / p < 1.5 ? p : raw / p < 3.5 ? 2 * p : raw / p < 7.5 ? 5 * p : 10 * p;
  std::vector<double> ticks;
  for (double k = std::ceil(lo / step); k * step <= hi + 1e-9 * step; ++k)
    ticks.push_back(k * step);
  return ticks;
}

void DrawText(cv::Mat& img, const std::string& s, cv::Point at, cv::Scalar colour = {40, 40, 40}) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, kFont, colour, 1, cv::LINE_AA);
}

void DrawPanel(cv::Mat& img, const Panel& p, int top, int width, int height) {
  const int x0 = kLeft, x1 = width - kRight, y0 = top + kTop, y1 = top + height - kBottom;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  auto ok = [&](double y) { return std::isfinite(y) && (!p.log_y || y > 0); };
  for (const Series& s : p.series) {
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!ok(s.y[i]) || !std::isfinite(s.x[i])) continue;
      const double y = p.log_y ? std::log10(s.y[i]) : s.y[i];
      xmin = std::min(xmin, s.x[i]), xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, y), ymax = std::max(ymax, y);
    }
  }
  DrawText(img, p.title, {x0, top + 18});
  cv::rectangle(img, {x0, y0}, {x1, y1}, {160, 160, 160});
  if (!(xmax >= xmin)) return;  // nothing to draw
  if (xmax == xmin) xmax = xmin + 1;
  if (ymax - ymin < 1e-12) ymin -= 0.5, ymax += 0.5;
  const double pad = 0.05 * (ymax - ymin);
  ymin -= pad, ymax += pad;
  auto px = [&](double x) { return x0 + static_cast<int>((x - xmin) / (xmax - xmin) * (x1 - x0)); };
  auto py = [&](double y) { return y1 - static_cast<int>((y - ymin) / (ymax - ymin) * (y1 - y0)); };
  for (int i = 0; i <= 4; ++i) {
    const double fy = ymin + (ymax - ymin) * i / 4.0;
    cv::line(img, {x0, py(fy)}, {x1, py(fy)}, {225, 225, 225});
    DrawText(img, Tick(p.log_y ? std::pow(10.0, fy) : fy), {4, py(fy) + 4});
  }
  for (const double fx : NiceTicks(xmin, xmax, 5)) {
    cv::line(img, {px(fx), y1}, {px(fx), y1 + 4}, {160, 160, 160});
    // Centred under its tick, but inside the image (the last one used to be cut off).
    const std::string label = Tick(fx);
    const int w = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, kFont, 1, nullptr).width;
    DrawText(img, label, {std::clamp(px(fx) - w / 2, 0, img.cols - w - 2), y1 + 16});
  }
  int baseline = 0;
  int legend_x =
      x0 + cv::getTextSize(p.title, cv::FONT_HERSHEY_SIMPLEX, kFont, 1, &baseline).width + 24;
  for (size_t si = 0; si < p.series.size(); ++si) {
    const Series& s = p.series[si];
    const cv::Scalar colour = kColours[si % std::size(kColours)];
    std::vector<cv::Point> points;
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (ok(s.y[i]) && std::isfinite(s.x[i]))
        points.emplace_back(px(s.x[i]), py(p.log_y ? std::log10(s.y[i]) : s.y[i]));
    if (points.size() > 1) cv::polylines(img, points, false, colour, 2, cv::LINE_AA);
    if (points.size() == 1) cv::circle(img, points[0], 3, colour, cv::FILLED);
    cv::line(img, {legend_x, top + 14}, {legend_x + 18, top + 14}, colour, 2);
    DrawText(img, s.name, {legend_x + 22, top + 18});
    legend_x += 34 + cv::getTextSize(s.name, cv::FONT_HERSHEY_SIMPLEX, kFont, 1, &baseline).width;
  }
}

}  // namespace

void WritePlot(const std::string& path, const std::vector<Panel>& panels, int width,
               int panel_height) {
  cv::Mat img(panel_height * static_cast<int>(std::max<size_t>(panels.size(), 1)), width, CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < panels.size(); ++i)
    DrawPanel(img, panels[i], static_cast<int>(i) * panel_height, width, panel_height);
  if (!cv::imwrite(path, img)) throw core::RuntimeError(path + ": cannot write the plot");
}

std::vector<std::vector<double>> ReadCsvColumns(const std::string& path,
                                                const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) throw core::RuntimeError(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::string cell;
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) header.push_back(cell);
  std::vector<int> index;
  for (const std::string& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw core::RuntimeError(path + ": no column '" + n + "'");
    index.push_back(static_cast<int>(it - header.begin()));
  }
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) cells.push_back(cell);
    for (size_t c = 0; c < index.size(); ++c) {
      const size_t i = static_cast<size_t>(index[c]);
      char* end = nullptr;
      const double v = i < cells.size() ? std::strtod(cells[i].c_str(), &end) : NAN;
      out[c].push_back(i < cells.size() && end != cells[i].c_str() ? v : NAN);
    }
  }
  return out;
}

}  // namespace anyact::tools
