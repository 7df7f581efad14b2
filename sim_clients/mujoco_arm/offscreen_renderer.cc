#include "sim_clients/mujoco_arm/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <cstring>

#include "core/error.h"

namespace anyact::sim::arm {

struct OffscreenRenderer::State {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's window; MuJoCo draws into its own FBO
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const RenderParams& params)
    : state_(std::make_unique<State>()), params_(params) {
  if (model->vis.global.offwidth < params.width || model->vis.global.offheight < params.height) {
    throw core::RuntimeError("model offscreen buffer is smaller than the requested image");
  }
  State& s = *state_;
  s.gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!s.gl) throw core::RuntimeError("OSMesa: cannot create a context");
  s.buffer.resize(static_cast<size_t>(params.width) * params.height * 4);
  if (!OSMesaMakeCurrent(s.gl, s.buffer.data(), GL_UNSIGNED_BYTE, params.width, params.height)) {
    OSMesaDestroyContext(s.gl);
    throw core::RuntimeError("OSMesa: cannot make the context current");
  }
  mjv_defaultScene(&s.scene);
  mjv_makeScene(model, &s.scene, 2000);
  mjv_defaultOption(&s.option);
  mjv_defaultCamera(&s.camera);
  mjr_defaultContext(&s.context);
  mjr_makeContext(model, &s.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &s.context);
}

OffscreenRenderer::~OffscreenRenderer() {
  State& s = *state_;
  // mjr_freeContext deletes GL names in whatever context is current: with another renderer's
  // current it would delete that one's framebuffers (same ids) and leave it rendering black.
  OSMesaMakeCurrent(s.gl, s.buffer.data(), GL_UNSIGNED_BYTE, params_.width, params_.height);
  mjr_freeContext(&s.context);
  mjv_freeScene(&s.scene);
  OSMesaDestroyContext(s.gl);
}

void OffscreenRenderer::Render(const mjModel* model, mjData* data, const std::string& camera,
                               std::vector<uint8_t>* rgb) {
  State& s = *state_;
  OSMesaMakeCurrent(s.gl, s.buffer.data(), GL_UNSIGNED_BYTE, params_.width, params_.height);
  const int cam = mj_name2id(model, mjOBJ_CAMERA, camera.c_str());
  if (cam < 0) throw core::RuntimeError("no camera named " + camera);
  s.camera.type = mjCAMERA_FIXED;
  s.camera.fixedcamid = cam;
  mjv_updateScene(model, data, &s.option, nullptr, &s.camera, mjCAT_ALL, &s.scene);
  s.scene.flags[mjRND_SHADOW] = params_.shadows;
  const mjrRect viewport = {0, 0, params_.width, params_.height};
  mjr_render(viewport, &s.scene, &s.context);
  const size_t row = static_cast<size_t>(params_.width) * 3;
  std::vector<uint8_t> bottom_up(row * params_.height);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &s.context);
  // OpenGL's rows start at the bottom; images start at the top.
  rgb->resize(bottom_up.size());
  for (int y = 0; y < params_.height; ++y) {
    std::memcpy(rgb->data() + y * row, bottom_up.data() + (params_.height - 1 - y) * row, row);
  }
}

}  // namespace anyact::sim::arm
