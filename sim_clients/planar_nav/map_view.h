#pragma once
// A top-down picture of a floor plan with the agent and its path, beside the egocentric view:
// what `anyact sim nav --render` writes, so that a person can see an episode.

#include <string>
#include <vector>

#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/floor_plan.h"

namespace cv {
class Mat;
}

namespace anyact::sim::nav {

// Draws the plan at `pixels_per_metre`, with the path, the goal, the agent's pose and the
// pillars (walkers) the camera drew, as outlined discs.
void DrawMap(const FloorPlan& plan, const std::vector<Vec2>& path, const Vec2* goal,
             const Pose& agent, double pixels_per_metre, cv::Mat* out,
             const std::vector<Pillar>& pillars = {});
// The egocentric frame (scaled to the map's height) beside the map, as one BGR image.
void ComposeView(const Frame& frame, const cv::Mat& map, cv::Mat* out);
// Writes a PNG; throws core::RuntimeError naming the path if it cannot.
void WritePng(const std::string& path, const cv::Mat& image);

}  // namespace anyact::sim::nav
