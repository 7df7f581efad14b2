#include "core/progress.h"

#include <cstdio>

#include "core/clock.h"

namespace anyact::core {

Progress::Progress(std::string label, int64_t total)
    : label_(std::move(label)), total_(total), start_ns_(SteadyNs()) {}

Progress::~Progress() { Draw(true); }

void Progress::Update(int64_t done) {
  done_ = done;
  if (SteadyNs() - last_draw_ns_ > 100'000'000) Draw(false);
}

void Progress::Draw(bool final) {
  last_draw_ns_ = SteadyNs();
  const double seconds = static_cast<double>(last_draw_ns_ - start_ns_) / 1e9;
  const double share = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
  const double rate = seconds > 0 ? done_ / seconds : 0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(share * kWidth);
  std::string bar(kWidth, ' ');
  for (int i = 0; i < filled && i < kWidth; ++i) bar[i] = '=';
  if (filled < kWidth) bar[filled] = '>';
  std::fprintf(stderr, "\r%s [%s] %3.0f%%  %lld/%lld  %.1f/s  %s %.0fs%s", label_.c_str(),
               bar.c_str(), share * 100, static_cast<long long>(done_),
               static_cast<long long>(total_), rate, final ? "took" : "eta", final ? seconds : eta,
               final ? "\n" : "   ");
  std::fflush(stderr);
}

}  // namespace anyact::core
