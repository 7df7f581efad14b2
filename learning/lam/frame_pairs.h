#pragma once
// Frame pairs (o_t, o_t+k) for the latent action model, with k about one second of each
// embodiment's frames (UniVLA section III-A). No libtorch here: tools and tests include it freely.
//
//   FramePairParams p;                                  // 1 s window
//   const int k = FrameInterval(FrameClock::Continuous(20.0), 50, p);   // 20
//   for (const FramePair& pair : SampleFramePairs(50, k, p.stride)) ...

#include <string>
#include <vector>

namespace anyact::learning::lam {

// How an embodiment's recording relates to time: one frame per control step.
struct FrameClock {
  double rate_hz = 0;     // control steps (= frames) per second; unused for discrete-step agents
  bool discrete = false;  // a discrete-step agent (navigation): one step per frame, no wall clock
  static FrameClock Continuous(double rate_hz) { return {rate_hz, false}; }
  static FrameClock Discrete() { return {0, true}; }
};

struct FramePairParams {
  double window_s = 1.0;  // the time a latent action spans (the paper's ~1 s)
  // Steps per second assumed for discrete-step agents, whose actions (forward 0.25 m, turn 15 deg)
  // have no control rate: a frame is one step, so k = round(window_s * discrete_rate_hz).
  double discrete_rate_hz = 1.0;
  int stride = 1;         // between the first frames of consecutive pairs
  void Validate() const;  // throws core::ConfigError naming the bad key and value
};

struct FramePair {
  int first = 0;   // t
  int second = 0;  // t + k
  bool operator==(const FramePair&) const = default;
};

// k = round(window_s * rate), at least 1 and at most num_frames - 1 (a short episode still gives
// one pair). Returns 0 when num_frames < 2. Throws core::ConfigError for a non-positive rate.
int FrameInterval(const FrameClock& clock, int num_frames, const FramePairParams& params);

// Every (t, t + k) with t = 0, stride, 2 * stride, ... and t + k < num_frames.
std::vector<FramePair> SampleFramePairs(int num_frames, int k, int stride = 1);

// The clock of a dataset's embodiment, from its spec.yaml: discrete when its actions are (a step
// is an event, as planar_nav's moves), continuous at control_rate_hz otherwise. Throws
// core::ConfigError naming an embodiment without a spec.
FrameClock ClockForEmbodiment(const std::string& embodiment, double control_rate_hz);

}  // namespace anyact::learning::lam
