#include "tools/episode_videos.h"

#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace anyact::tools {

EpisodeVideos::EpisodeVideos(std::string dir, std::string prefix, double fps)
    : dir_(std::move(dir)), prefix_(std::move(prefix)), fps_(fps) {
  if (!dir_.empty()) std::filesystem::create_directories(dir_);
}

void EpisodeVideos::Frame(uint64_t episode_id, int task, int trial,
                          const sim::EnvObservation& obs) {
  if (dir_.empty()) return;
  if (episode_id != episode_ || !writer_.isOpened()) {
    episode_ = episode_id;
    const std::string path = dir_ + "/" + prefix_ + "_task" + std::to_string(task) + "_trial" +
                             std::to_string(trial) + ".mp4";
    if (!writer_.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_,
                      cv::Size(obs.width * 2, obs.height * 2)))
      throw core::RuntimeError("cannot open video " + path);
  }
  const cv::Mat rgb(obs.height, obs.width, CV_8UC3, const_cast<uint8_t*>(obs.rgb.data()));
  cv::Mat bgr, big;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, big, cv::Size(), 2, 2, cv::INTER_NEAREST);
  writer_.write(big);
}

}  // namespace anyact::tools
