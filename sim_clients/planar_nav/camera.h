#pragma once
// The egocentric camera: a pinhole at eye height with a 90 degree horizontal field of view,
// rendered by casting one ray per column through the Box2D world (walls and furniture with their
// heights, floor colour per room), with optional depth. Pillars (walkers.h) that are drawn but not
// simulated stand among the walls in depth order.

#include <cstdint>
#include <vector>

#include "sim_clients/planar_nav/walkers.h"
#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {

struct CameraParams {
  int width = 128;           // pixels
  int height = 128;          // pixels
  double hfov_deg = 90.0;    // horizontal field of view
  double eye_height = 1.25;  // metres, habitat's camera height
  double max_distance = 30;  // metres
  bool depth = false;        // also fill Frame::depth
};

struct Frame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // height x width x 3, row-major, top row first
  std::vector<float> depth;  // height x width metres along the optical axis; empty unless asked
};

class Camera {
 public:
  explicit Camera(const CameraParams& params = {}) : params_(params) {}
  void Render(const World& world, const Pose& pose, Frame* frame,
              const std::vector<Pillar>& pillars = {}) const;
  const CameraParams& params() const { return params_; }

 private:
  CameraParams params_;
};

}  // namespace anyact::sim::nav
