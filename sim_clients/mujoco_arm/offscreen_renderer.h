#pragma once
// Offscreen RGB rendering of a MuJoCo scene on the CPU, through Mesa's OSMesa. One renderer per
// thread; shadows and multisampling (4x in the model's <quality offsamples>) cost about 5x a frame
// at 128 px, so they are off unless asked for.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim_clients/mujoco_arm/camera_motion.h"
#include "sim_clients/mujoco_arm/distractors.h"

namespace anyact::sim::arm {

struct RenderParams {
  int width = 128;
  int height = 128;
  bool shadows = false;
};

class OffscreenRenderer {
 public:
  // Throws core::RuntimeError when no OSMesa context can be made, or when the model's offscreen
  // buffer (<visual><global offwidth offheight>) is smaller than the image.
  OffscreenRenderer(const mjModel* model, const RenderParams& params = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders from the named camera, displaced by offset, into rgb (height x width x 3, top row
  // first), with the extra spheres drawn into the scene (as many as it has room for).
  void Render(const mjModel* model, mjData* data, const std::string& camera,
              std::vector<uint8_t>* rgb, const CameraOffset& offset = {},
              const std::vector<VisualSphere>& extra = {});
  // Per pixel (top row first), the id of the model geom seen there; -1 for the background and
  // for drawn-only decorations. For tests of what a camera shows.
  void RenderGeomIds(const mjModel* model, mjData* data, const std::string& camera,
                     std::vector<int>* ids);
  int width() const { return params_.width; }
  int height() const { return params_.height; }

 private:
  void Draw(const mjModel* model, mjData* data, const std::string& camera,
            const CameraOffset& offset, const std::vector<VisualSphere>& extra, bool segment,
            std::vector<uint8_t>* rgb);
  struct State;
  std::unique_ptr<State> state_;
  RenderParams params_;
};

}  // namespace anyact::sim::arm
