#pragma once
// Episode videos from the robot's own camera: DIR/<prefix>_task<T>_trial<N>.mp4, frames at 2x
// (`anyact client --video`, `anyact eval offline --render`). An empty DIR writes nothing.

#include <cstdint>
#include <string>

#include <opencv2/videoio.hpp>

#include "sim_clients/environment.h"

namespace anyact::tools {

class EpisodeVideos {
 public:
  EpisodeVideos(std::string dir, std::string prefix, double fps);
  // Appends a frame to the episode's video, opening it at the episode's first frame.
  void Frame(uint64_t episode_id, int task, int trial, const sim::EnvObservation& obs);

 private:
  std::string dir_, prefix_;
  double fps_;
  uint64_t episode_ = 0;
  cv::VideoWriter writer_;
};

}  // namespace anyact::tools
