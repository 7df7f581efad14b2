#include "sim_clients/mujoco_arm/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim_clients/mujoco_arm/predicates.h"

namespace anyact::sim::arm {
namespace {

template <typename A, typename B>
std::array<double, 3> Cross(const A& a, const B& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// v turned by angle about the unit axis (Rodrigues).
void Turn(float* v, const std::array<double, 3>& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double dot = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
  const std::array<double, 3> cross = Cross(axis, v);
  for (int i = 0; i < 3; ++i)
    v[i] = static_cast<float>(v[i] * c + cross[i] * s + axis[i] * dot * (1 - c));
}

// Moves the scene's (stereo pair of) GL cameras by offset.
void Displace(mjvScene* scene, const CameraOffset& offset) {
  const std::array<double, 3> up = {0, 0, 1};
  for (mjvGLCamera& cam : scene->camera) {
    for (int i = 0; i < 3; ++i) cam.pos[i] += static_cast<float>(offset.shift[i]);
    Turn(cam.forward, up, offset.yaw);
    Turn(cam.up, up, offset.yaw);
    std::array<double, 3> right = Cross(cam.forward, cam.up);
    const double n = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
    if (n < 1e-9) continue;
    for (double& r : right) r /= n;
    Turn(cam.forward, right, offset.pitch);
    Turn(cam.up, right, offset.pitch);
  }
}

// Appends drawn-only spheres to the scene; they cast shadows like its own geoms.
void AddSpheres(mjvScene* scene, const std::vector<VisualSphere>& spheres) {
  const mjtNum eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (const VisualSphere& s : spheres) {
    if (scene->ngeom >= scene->maxgeom) return;
    const mjtNum size[3] = {s.radius, s.radius, s.radius};
    mjvGeom* g = &scene->geoms[scene->ngeom++];
    mjv_initGeom(g, mjGEOM_SPHERE, size, s.pos.data(), eye, s.rgba.data());
    g->category = mjCAT_DECOR;
  }
}

// A stove's burner (the geom `<stove>_burner`) and its knob (the joint `<stove>_knob`).
struct Burner {
  int geom, knob;
};

std::vector<Burner> FindBurners(const mjModel* m) {
  std::vector<Burner> burners;
  const std::string end = "_burner";
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string n = name ? name : "";
    if (n.size() <= end.size() || !n.ends_with(end)) continue;
    const std::string knob = n.substr(0, n.size() - end.size()) + "_knob";
    const int j = mj_name2id(m, mjOBJ_JOINT, knob.c_str());
    if (j >= 0) burners.push_back({g, j});
  }
  return burners;
}

// A burner glows orange while its knob is on (LIBERO's stove shows its flame), so the camera
// tells an on stove from an off one.
void Glow(const mjModel* m, const mjData* d, const std::vector<Burner>& burners, mjvScene* scene) {
  for (const Burner& b : burners) {
    if (!IsTurnedOn(m, d, b.knob)) continue;
    for (int i = 0; i < scene->ngeom; ++i) {
      mjvGeom& g = scene->geoms[i];
      if (g.objtype != mjOBJ_GEOM || g.objid != b.geom) continue;
      const float glow[4] = {1.0f, 0.3f, 0.02f, 1.0f};
      std::memcpy(g.rgba, glow, sizeof glow);
      g.emission = 0.5f;
    }
  }
}

}  // namespace

struct OffscreenRenderer::State {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's window; MuJoCo draws into its own FBO
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  std::vector<Burner> burners;  // of the model this renderer was made for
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
  s.burners = FindBurners(model);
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
                               std::vector<uint8_t>* rgb, const CameraOffset& offset,
                               const std::vector<VisualSphere>& extra) {
  Draw(model, data, camera, offset, extra, /*segment=*/false, rgb);
}

void OffscreenRenderer::RenderGeomIds(const mjModel* model, mjData* data, const std::string& camera,
                                      std::vector<int>* ids) {
  std::vector<uint8_t> rgb;
  Draw(model, data, camera, {}, {}, /*segment=*/true, &rgb);
  const mjvScene& scene = state_->scene;
  ids->assign(rgb.size() / 3, -1);
  for (size_t i = 0; i < ids->size(); ++i) {
    // MuJoCo paints each scene geom in the colour segid + 1; 0 is the background.
    const int seg = rgb[3 * i] | (rgb[3 * i + 1] << 8) | (rgb[3 * i + 2] << 16);
    if (seg == 0 || seg > scene.ngeom) continue;
    const mjvGeom& g = scene.geoms[seg - 1];
    if (g.objtype == mjOBJ_GEOM) (*ids)[i] = g.objid;
  }
}

void OffscreenRenderer::Draw(const mjModel* model, mjData* data, const std::string& camera,
                             const CameraOffset& offset, const std::vector<VisualSphere>& extra,
                             bool segment, std::vector<uint8_t>* rgb) {
  State& s = *state_;
  OSMesaMakeCurrent(s.gl, s.buffer.data(), GL_UNSIGNED_BYTE, params_.width, params_.height);
  const int cam = mj_name2id(model, mjOBJ_CAMERA, camera.c_str());
  if (cam < 0) throw core::RuntimeError("no camera named " + camera);
  s.camera.type = mjCAMERA_FIXED;
  s.camera.fixedcamid = cam;
  mjv_updateScene(model, data, &s.option, nullptr, &s.camera, mjCAT_ALL, &s.scene);
  Glow(model, data, s.burners, &s.scene);
  Displace(&s.scene, offset);
  AddSpheres(&s.scene, extra);
  s.scene.flags[mjRND_SHADOW] = params_.shadows && !segment;
  s.scene.flags[mjRND_SEGMENT] = segment;
  s.scene.flags[mjRND_IDCOLOR] = segment;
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
