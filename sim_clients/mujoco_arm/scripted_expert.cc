#include "sim_clients/mujoco_arm/scripted_expert.h"

#include <algorithm>
#include <cmath>

#include "core/log.h"
#include "core/random.h"
#include "sim_clients/mujoco_arm/scene_xml.h"

namespace anyact::sim::arm {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWaypointTimeout = 4.0;  // seconds before a waypoint is given up

double Top(const ArmScene& scene, const SceneObject& o) {
  if (!IsMovable(o.kind)) {
    switch (o.kind) {
      case ObjectKind::kStove:
        return 0.035;
      case ObjectKind::kRack:
      case ObjectKind::kCaddy:
        return 2 * o.half[2];
      default:
        return 0;  // the cabinet: never carried over
    }
  }
  const double z = scene.BodyPosition(scene.Body(o.name))[2];
  return z - OriginAboveBottom(o) + ObjectHeight(o);
}

// Clearance of a point from everything on the table but `self`: negative inside a footprint.
double Clearance(const ArmScene& scene, const std::string& self, double x, double y) {
  double best = 1e9;
  for (const TaskObject& t : scene.task().objects) {
    const SceneObject& o = t.object;
    if (o.name == self) continue;
    if (IsMovable(o.kind)) {
      const auto p = scene.BodyPosition(scene.Body(o.name));
      best = std::min(best, std::hypot(x - p[0], y - p[1]) - FootprintRadius(o));
    } else {
      const auto h = FixtureHalfExtent(o);
      const double dx = std::abs(x - o.pos[0]) - h[0], dy = std::abs(y - o.pos[1]) - h[1];
      best = std::min(best, dx > 0 || dy > 0 ? std::hypot(std::max(dx, 0.0), std::max(dy, 0.0))
                                             : std::max(dx, dy));
    }
  }
  return best;
}

// The grasp yaw whose open fingertips are furthest from the neighbours, among the ones that fit:
// a bowl any way round, a box across either side narrow enough (the narrow side preferred),
// round things across either face of their collision box, a mug only beside its handle.
double ChooseGraspYaw(const ArmScene& scene, const SceneObject& o) {
  const int body = scene.Body(o.name);
  const auto p = scene.BodyPosition(body);
  const double theta = scene.BodyYaw(body);
  std::vector<std::pair<double, double>> candidates;  // yaw, preference
  switch (o.kind) {
    case ObjectKind::kBowl:
      for (int k = 0; k < 4; ++k) candidates.push_back({k * kPi / 4, 0});
      break;
    case ObjectKind::kBox: {
      const double narrow = GraspYaw(o);
      candidates.push_back({theta + narrow, 0.01});
      if (2 * std::max(o.half[0], o.half[1]) < 2 * kFingerOpen - 0.015) {
        candidates.push_back({theta + narrow + kPi / 2, 0});
      }
      break;
    }
    case ObjectKind::kMug:
      candidates.push_back({theta, 0});
      break;
    default:
      candidates.push_back({theta, 0});
      candidates.push_back({theta + kPi / 2, 0});
  }
  double best_yaw = candidates[0].first, best = -1e9;
  for (const auto& [yaw, preference] : candidates) {
    // The fingers lie along the closing axis (sin yaw, -cos yaw), 6 cm out.
    const double fx = 0.06 * std::sin(yaw), fy = -0.06 * std::cos(yaw);
    const double c = std::min(Clearance(scene, o.name, p[0] + fx, p[1] + fy),
                              Clearance(scene, o.name, p[0] - fx, p[1] - fy)) +
                     preference;
    if (c > best + 1e-6) best = c, best_yaw = yaw;
  }
  return best_yaw;
}

}  // namespace

ScriptedExpert::ScriptedExpert(ArmScene* scene, const ExpertParams& params)
    : scene_(scene), params_(params) {
  Reset();
}

void ScriptedExpert::Reset() {
  queue_.clear();
  skill_ = phase_ = retries_ = 0;
  steps_on_waypoint_ = held_steps_ = 0;
  planned_ = false;
  last_yaw_ = YawOf(scene_->robot().GripperPose());
  rng_ = params_.seed;
}

double ScriptedExpert::Uniform(double lo, double hi) { return core::Uniform(&rng_, lo, hi); }

void ScriptedExpert::Go(const std::array<double, 3>& p, double yaw, double grip, double speed,
                        double tolerance, double hold) {
  const double v = params_.variation;
  if (v > 0) speed *= Uniform(1 - 0.35 * v, 1 + 0.5 * v);
  queue_.push_back({p, yaw, grip, speed, tolerance, hold});
  last_yaw_ = yaw;
  cursor_ = p;
}

void ScriptedExpert::NextSkill() {
  ++skill_;
  phase_ = retries_ = 0;
}

double ScriptedExpert::TransitHeight(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                     double hang, const std::string& held) const {
  // Footprints on the table with their tops: x0, x1, y0, y1, top.
  std::vector<std::array<double, 5>> boxes;
  const mjModel* m = scene_->robot().model();
  const mjData* d = scene_->robot().data();
  for (const TaskObject& t : scene_->task().objects) {
    const SceneObject& o = t.object;
    if (o.name == held) continue;
    if (IsMovable(o.kind)) {
      const auto p = scene_->BodyPosition(scene_->Body(o.name));
      const double r = FootprintRadius(o);
      boxes.push_back({p[0] - r, p[0] + r, p[1] - r, p[1] + r, Top(*scene_, o)});
      continue;
    }
    const auto h = FixtureHalfExtent(o);
    const double top = o.kind == ObjectKind::kCabinet ? 3 * kDrawerPitch + 0.01 : Top(*scene_, o);
    boxes.push_back({o.pos[0] - h[0], o.pos[0] + h[0], o.pos[1] - h[1], o.pos[1] + h[1], top});
    if (o.kind != ObjectKind::kCabinet) continue;
    // Each drawer as far as it is pulled out, with its handle.
    for (const char* which : {"_bottom", "_middle", "_top"}) {
      const std::string drawer = o.name + which;
      const double q = d->qpos[m->jnt_qposadr[scene_->Joint(drawer + "_slide")]];
      const double z = scene_->BodyPosition(scene_->Body(drawer))[2];
      const double front = o.pos[0] - kCabinetHalfDepth + q;
      boxes.push_back({front - kHandleStandoff - 0.006, o.pos[0] - kCabinetHalfDepth,
                       o.pos[1] - h[1], o.pos[1] + h[1],
                       z + (q < -0.01 ? kDrawerPitch : kHandleHeight + 0.006)});
    }
  }
  constexpr double kMargin = 0.07;  // the open fingers and the palm around the grip site
  double top = std::max(a[2], b[2]);
  const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
  const int n = std::max(1, static_cast<int>(len / 0.01));
  for (int i = 0; i <= n; ++i) {
    const double x = a[0] + (b[0] - a[0]) * i / n, y = a[1] + (b[1] - a[1]) * i / n;
    for (const auto& box : boxes) {
      if (x > box[0] - kMargin && x < box[1] + kMargin && y > box[2] - kMargin &&
          y < box[3] + kMargin) {
        top = std::max(top, box[4] + hang + 0.025);
      }
    }
  }
  return top;
}

void ScriptedExpert::Travel(const std::array<double, 3>& to, double yaw, double grip, double hang,
                            const std::string& held) {
  const std::array<double, 3> from = cursor_;
  const double sl = params_.slow_speed, f = params_.fast_speed, v = params_.variation;
  const double len = std::hypot(to[0] - from[0], to[1] - from[1]);
  if (v <= 0 || len < 0.05) {
    const double transit = TransitHeight(from, to, hang, held);
    if (transit > from[2] + 0.005) Go({from[0], from[1], transit}, last_yaw_, grip, sl, 0.015);
    Go({to[0], to[1], transit}, yaw, grip, f, 0.012);
    if (transit > to[2] + 0.005) Go(to, yaw, grip, f, 0.01);
    return;
  }
  // Bent through a via point part way across, off to one side of the line and higher.
  const double along = Uniform(0.3, 0.7), side = Uniform(-0.06, 0.06) * v;
  const double ux = (to[0] - from[0]) / len, uy = (to[1] - from[1]) / len;
  std::array<double, 3> via = {from[0] + along * (to[0] - from[0]) - side * uy,
                               from[1] + along * (to[1] - from[1]) + side * ux, 0};
  const double transit =
      std::max(TransitHeight(from, via, hang, held), TransitHeight(via, to, hang, held));
  via[2] = transit + Uniform(0, 0.04) * v;
  if (transit > from[2] + 0.005) Go({from[0], from[1], transit}, last_yaw_, grip, sl, 0.015);
  Go(via, last_yaw_ + std::remainder(yaw - last_yaw_, kPi) / 2, grip, f, 0.02);
  Go({to[0], to[1], transit}, yaw, grip, f, 0.012);
  if (transit > to[2] + 0.005) Go(to, yaw, grip, f, 0.01);
}

void ScriptedExpert::PlanPickPlace(const Skill& s) {
  const SceneObject& o = scene_->Object(s.object);
  const int body = scene_->Body(s.object);
  const auto p = scene_->BodyPosition(body);
  const Pose3 now = scene_->robot().GripperPose();
  const double bottom = p[2] - OriginAboveBottom(o), height = ObjectHeight(o);
  const double sl = params_.slow_speed;
  if (phase_ == 0) {
    const double yaw = ChooseGraspYaw(*scene_, o);
    // As low as the palm allows (it sits 5.5 cm above the fingertips): tall bottles held high
    // swing out of the fingers.
    grasp_offset_ = std::max(std::min(0.012, height / 3), height - 0.05);
    const double grasp_z = bottom + grasp_offset_;
    const double hover = std::max(grasp_z + 0.08, bottom + height + 0.05);
    start_z_ = p[2];
    yaw_offset_ = yaw - scene_->BodyYaw(body);
    // Open where it is first (a retry may start holding nothing).
    Go(now.position, last_yaw_, -1, sl, 0.02, 0.2);
    Travel({p[0], p[1], hover}, yaw, -1, 0, s.object);
    Go({p[0], p[1], grasp_z}, yaw, -1, sl, 0.006);
    // Close while easing up 3 mm: holding still would be all no-ops, which the
    // dataset filter drops (and the replay would then lift before the fingers close).
    Go({p[0], p[1], grasp_z + 0.003}, yaw, 1, 0.01, 0.006, 0.1);
    Go({p[0], p[1], hover}, yaw, 1, sl, 0.01);
    return;
  }
  // Phase 1: carry to the target and let go just above its surface (or drop into a tight box).
  double x, y, surface;
  bool drop = false;
  if (scene_->IsObject(s.target)) {
    const SceneObject& t = scene_->Object(s.target);
    const auto q = scene_->BodyPosition(scene_->Body(s.target));
    x = q[0], y = q[1];
    const double t_bottom = q[2] - OriginAboveBottom(t);
    surface = t.kind == ObjectKind::kBowl ? t_bottom + 0.006 : t_bottom + ObjectHeight(t);
  } else {
    const int site = scene_->Site(s.target);
    const auto c = scene_->SitePosition(site);
    const auto size = scene_->SiteSize(site);
    x = c[0], y = c[1];
    // A container's floor is the bottom of its region box; a surface is its top face.
    const bool container = s.target.find("contain") != std::string::npos ||
                           (s.target.find("cabinet") != std::string::npos &&
                            s.target.find("_top_side") == std::string::npos);
    surface = container ? c[2] - size[2] : c[2] + size[2];
    drop = container && std::min(size[0], size[1]) < 0.06;
    if (drop) surface = c[2] + size[2] + 0.005;  // fingertips clear the rim
  }
  x += s.dx, y += s.dy;
  // Let go 6 mm above the surface: higher and tall things topple when they land.
  const double release = drop ? surface + 0.012 : surface + 0.006 + grasp_offset_;
  // Boxes go down square to the world (into compartments); a mug set beside another at an
  // offset turns its handle across the offset, clear of its neighbour (either way round: the
  // gripper may turn the shorter way, by pi); the rest keep the grasp's yaw.
  double yaw = YawOf(now);
  if (o.kind == ObjectKind::kBox) yaw = yaw_offset_;
  if (o.kind == ObjectKind::kMug && std::hypot(s.dx, s.dy) > 0) {
    yaw = std::atan2(s.dy, s.dx) + kPi / 2 + yaw_offset_;
  }
  Travel({x, y, release + 0.04}, yaw, 1, grasp_offset_, s.object);
  Go({x, y, release}, yaw, 1, sl / 2, 0.008);
  Go({x, y, release + 0.01}, yaw, -1, 0.025, 0.003, 0.1);  // open while easing up
  Go({x, y, release + 0.08}, yaw, -1, sl, 0.02);
}

void ScriptedExpert::PlanDrawer(const Skill& s, bool open) {
  // The drawer body's origin is at its tray's centre line; its front faces -x (cabinet yaw 0).
  const int body = scene_->Body(s.object);
  const auto d = scene_->BodyPosition(body);
  const double front = d[0] - kCabinetHalfDepth;
  const double bar = front - kHandleStandoff;
  const double handle_z = d[2] + kHandleHeight;
  const double hover = 3 * kDrawerPitch + 0.06;  // above the cabinet
  const Pose3 now = scene_->robot().GripperPose();
  const double sl = params_.slow_speed, w = params_.work_speed;
  Go(now.position, last_yaw_, 1, sl, 0.02, 0.3);
  if (open) {
    // Hook: closed fingers down into the gap between the front and the bar, then pull.
    const double gap = front - (kHandleStandoff - 0.006) / 2;
    const double z = handle_z - 0.012;
    Travel({gap, d[1], hover}, 0, 1, 0, "");
    Go({gap, d[1], z}, 0, 1, sl, 0.004);
    Go({gap + kDrawerOpen - 0.01, d[1], z}, 0, 1, w, 0.006);
    Go({gap + kDrawerOpen - 0.01, d[1], handle_z + 0.1}, 0, 1, sl, 0.02);
  } else {
    // Push the bar from the robot's side until the slide passes 0 (LIBERO's "closed").
    const int joint = scene_->Joint(s.object + "_slide");
    const double q = scene_->robot().data()->qpos[scene_->robot().model()->jnt_qposadr[joint]];
    const double x = bar - 0.006 - 0.014;
    const double z = handle_z - 0.01;
    Travel({x, d[1], handle_z + 0.06}, 0, 1, 0, "");
    Go({x, d[1], z}, 0, 1, sl, 0.005);
    Go({x - q + 0.012, d[1], z}, 0, 1, w, 0.006);
    Go({x - q - 0.03, d[1], z}, 0, 1, sl, 0.01);
    Go({x - q - 0.03, d[1], handle_z + 0.08}, 0, 1, sl, 0.02);
  }
}

void ScriptedExpert::PlanStove(const Skill& s) {
  const int knob = scene_->Body(s.object + "_knob_body");
  const auto k = scene_->BodyPosition(knob);
  const int joint = scene_->Joint(s.object + "_knob");
  const double q = scene_->robot().data()->qpos[scene_->robot().model()->jnt_qposadr[joint]];
  // The closed fingers push the lever round from behind, thin side first: their closing axis
  // radial (yaw = angle + pi/2), `lag` radians behind the lever, `r` out from the axis.
  const double r = 0.05, lag = 0.5, end = kPi + 1.1;
  const double z = k[2] + 0.006;
  auto at = [&](double angle) {
    return std::array<double, 3>{k[0] + r * std::cos(angle), k[1] + r * std::sin(angle), z};
  };
  const Pose3 now = scene_->robot().GripperPose();
  const double sl = params_.slow_speed;
  Go(now.position, last_yaw_, 1, sl, 0.02, 0.3);
  const double start = kPi + q - lag;
  auto above = at(start);
  above[2] = z + 0.06;
  Travel(above, start + kPi / 2, 1, 0, "");
  Go(at(start), start + kPi / 2, 1, sl, 0.004);
  for (double a = start + 0.15; a <= end - lag + 1e-9; a += 0.15) {
    Go(at(a), a + kPi / 2, 1, params_.work_speed, 0.006);
  }
  auto up = at(end - lag);
  up[2] = z + 0.08;
  Go(up, end - lag + kPi / 2, 1, sl, 0.02);
}

void ScriptedExpert::PlanPush(const Skill& s) {
  const SceneObject& o = scene_->Object(s.object);
  const auto p = scene_->BodyPosition(scene_->Body(s.object));
  const auto t = scene_->SitePosition(scene_->Site(s.target));
  double u[2] = {t[0] - p[0], t[1] - p[1]};
  const double dist = std::hypot(u[0], u[1]);
  u[0] /= dist, u[1] /= dist;
  const double back = o.half[0] + 0.02;  // finger centre behind the object's centre
  const double yaw = std::atan2(u[1], u[0]);
  const double z = kTableTop + 0.006;
  const Pose3 now = scene_->robot().GripperPose();
  const double sl = params_.slow_speed;
  Go(now.position, last_yaw_, 1, sl, 0.02, 0.3);
  Travel({p[0] - u[0] * back, p[1] - u[1] * back, 0.08}, yaw, 1, 0, s.object);
  Go({p[0] - u[0] * back, p[1] - u[1] * back, z}, yaw, 1, sl, 0.005);
  // Push the object's centre 1 cm past the region's centre.
  const double end = dist + 0.01 - back;
  Go({p[0] + u[0] * end, p[1] + u[1] * end, z}, yaw, 1, params_.work_speed, 0.006);
  Go({p[0] + u[0] * (end - 0.03), p[1] + u[1] * (end - 0.03), z}, yaw, 1, sl, 0.01);
  Go({p[0] + u[0] * (end - 0.03), p[1] + u[1] * (end - 0.03), 0.1}, yaw, 1, sl, 0.02);
}

bool ScriptedExpert::PhaseWorked(const Skill& s) {
  switch (s.kind) {
    case Skill::kPickPlace:
      if (phase_ == 0) {
        const double z = scene_->BodyPosition(scene_->Body(s.object))[2];
        return z > start_z_ + 0.03 && scene_->robot().GripperOpening() > 0.004;
      }
      return true;
    case Skill::kOpenDrawer:
      return scene_->Holds({Predicate::kOpen, s.object});
    case Skill::kCloseDrawer:
      return scene_->Holds({Predicate::kClose, s.object});
    case Skill::kTurnOnStove:
      return scene_->Holds({Predicate::kTurnOn, s.object});
    case Skill::kPush:
      return scene_->Holds({Predicate::kOn, s.object, s.target});
  }
  return true;
}

void ScriptedExpert::PlanPhase() {
  const Skill& s = scene_->task().plan[skill_];
  const int phases = s.kind == Skill::kPickPlace ? 2 : 1;
  if (phase_ >= phases) {
    NextSkill();
    return;
  }
  cursor_ = scene_->robot().GripperPose().position;
  switch (s.kind) {
    case Skill::kPickPlace:
      PlanPickPlace(s);
      break;
    case Skill::kOpenDrawer:
      PlanDrawer(s, true);
      break;
    case Skill::kCloseDrawer:
      PlanDrawer(s, false);
      break;
    case Skill::kTurnOnStove:
      PlanStove(s);
      break;
    case Skill::kPush:
      PlanPush(s);
      break;
  }
  planned_ = true;
}

std::vector<double> ScriptedExpert::Act() {
  ArmRobot& robot = scene_->robot();
  while (queue_.empty() && !done()) {
    if (planned_) {
      planned_ = false;
      const Skill& s = scene_->task().plan[skill_];
      const bool worked = PhaseWorked(s);
      core::LogDebug("expert: skill {} phase {} {} (retry {})", skill_, phase_,
                     worked ? "worked" : "failed", retries_);
      if (worked) {
        ++phase_;
        retries_ = 0;
      } else if (++retries_ > params_.max_retries) {
        NextSkill();  // give up; the episode's success check has the last word
        continue;
      }
    }
    if (done()) break;
    PlanPhase();
  }
  if (done()) return robot.NoOp();
  const double dt = 1.0 / robot.design().control_rate_hz;
  const Pose3 pose = robot.GripperPose();
  // Advance past reached waypoints (holding where asked), or ones that take too long.
  while (!queue_.empty()) {
    const Waypoint& w = queue_.front();
    double err = 0;
    for (int i = 0; i < 3; ++i) err += std::pow(w.position[i] - pose.position[i], 2);
    double yaw_err = std::remainder(w.yaw - YawOf(pose), kPi);
    const bool reached = std::sqrt(err) < w.tolerance && std::abs(yaw_err) < 0.08;
    if (reached && held_steps_ * dt >= w.hold) {
      core::LogDebug("expert: reached {:.3f} {:.3f} {:.3f} grip {}", w.position[0], w.position[1],
                     w.position[2], w.grip);
      queue_.pop_front();
      steps_on_waypoint_ = held_steps_ = yaw_wait_steps_ = 0;
      continue;
    }
    if (reached) ++held_steps_;
    // In place but the yaw lags (a wrist at its limit): after a second, go on without it.
    if (std::sqrt(err) < w.tolerance && !reached && ++yaw_wait_steps_ * dt > 1.0) {
      queue_.pop_front();
      steps_on_waypoint_ = held_steps_ = yaw_wait_steps_ = 0;
      continue;
    }
    if (++steps_on_waypoint_ * dt > kWaypointTimeout + w.hold) {
      core::LogDebug("expert: gave up on {:.3f} {:.3f} {:.3f} at {:.3f} {:.3f} {:.3f}",
                     w.position[0], w.position[1], w.position[2], pose.position[0],
                     pose.position[1], pose.position[2]);
      queue_.pop_front();
      steps_on_waypoint_ = held_steps_ = yaw_wait_steps_ = 0;
      continue;
    }
    return robot.ActionToward(w.position, w.yaw, w.grip, w.speed * dt);
  }
  return Act();  // the phase ended: check it and plan the next
}

}  // namespace anyact::sim::arm
