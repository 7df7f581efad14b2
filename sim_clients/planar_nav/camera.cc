#include "sim_clients/planar_nav/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace anyact::sim::nav {
namespace {

constexpr Rgb kCeiling{235, 235, 230};

// Darker with distance and on walls facing away from the light, so that depth reads in RGB.
Rgb Shade(Rgb c, double distance, double facing) {
  const double k = (0.55 + 0.45 * facing) / (1.0 + 0.06 * distance);
  auto f = [&](unsigned char v) { return static_cast<uint8_t>(std::clamp(v * k, 0.0, 255.0)); };
  return {f(c.r), f(c.g), f(c.b)};
}

// Where a ray from `origin` along the unit `dir` enters the pillar, as a hit; none when it misses,
// starts inside it, or meets it beyond max_distance.
bool HitPillar(const Pillar& p, Vec2 origin, Vec2 dir, double max_distance, RayHit* hit) {
  const Vec2 m = origin - p.centre;
  const double b = Dot(m, dir), c = Dot(m, m) - p.radius * p.radius;
  const double disc = b * b - c;
  if (c <= 0 || disc < 0) return false;
  const double t = -b - std::sqrt(disc);
  if (t <= 0 || t > max_distance) return false;
  const Vec2 at = origin + dir * t - p.centre;
  *hit = {t, p.height, p.colour, at * (1 / p.radius), -1};
  return true;
}

}  // namespace

void Camera::Render(const World& world, const Pose& pose, Frame* frame,
                    const std::vector<Pillar>& pillars) const {
  const int w = params_.width, h = params_.height;
  frame->width = w;
  frame->height = h;
  frame->rgb.assign(static_cast<size_t>(w) * h * 3, 0);
  if (params_.depth) frame->depth.assign(static_cast<size_t>(w) * h, 0.f);
  const double tan_half = std::tan(params_.hfov_deg * std::numbers::pi / 360.0);
  const double focal = (w / 2.0) / tan_half;  // pixels; square pixels
  const double horizon = h / 2.0;
  const Vec2 light = FromAngle(0.7);
  std::vector<RayHit> hits;
  auto put = [&](int x, int y, Rgb c, double z) {
    uint8_t* px = &frame->rgb[(static_cast<size_t>(y) * w + x) * 3];
    px[0] = c.r;
    px[1] = c.g;
    px[2] = c.b;
    if (params_.depth) frame->depth[static_cast<size_t>(y) * w + x] = static_cast<float>(z);
  };
  for (int x = 0; x < w; ++x) {
    // Perspective-correct ray through the pixel column's centre.
    const double offset = std::atan(((w / 2.0) - (x + 0.5)) / focal);
    const double yaw = pose.yaw + offset;
    world.CastRay(pose.position, yaw, params_.max_distance, &hits);
    if (!pillars.empty()) {
      RayHit hit;
      for (const Pillar& p : pillars) {
        if (HitPillar(p, pose.position, FromAngle(yaw), params_.max_distance, &hit))
          hits.push_back(hit);
      }
      std::sort(hits.begin(), hits.end(),
                [](const RayHit& a, const RayHit& b) { return a.distance < b.distance; });
    }
    // Floor and ceiling first, then surfaces from far to near so that nearer ones cover.
    for (int y = 0; y < h; ++y) {
      const double dy = (y + 0.5) - horizon;
      if (dy <= 0) {
        put(x, y, kCeiling, params_.max_distance);
        continue;
      }
      const double z = params_.eye_height * focal / dy;  // along the optical axis
      const Vec2 p = pose.position + FromAngle(yaw) * (z / std::cos(offset));
      const int room = world.plan().RoomAt(p);
      const Rgb floor = room >= 0 ? world.plan().rooms[room].floor : Rgb{60, 60, 60};
      put(x, y, Shade(floor, z, 0.6), z);
    }
    for (auto it = hits.rbegin(); it != hits.rend(); ++it) {
      const double z = std::max(it->distance * std::cos(offset), 1e-3);
      const int top =
          static_cast<int>(std::floor(horizon - (it->height - params_.eye_height) * focal / z));
      const int bottom = static_cast<int>(std::ceil(horizon + params_.eye_height * focal / z));
      const Rgb c = Shade(it->colour, z, std::abs(Dot(it->normal, light)));
      for (int y = std::max(top, 0); y < std::min(bottom, h); ++y) put(x, y, c, z);
    }
  }
}

}  // namespace anyact::sim::nav
