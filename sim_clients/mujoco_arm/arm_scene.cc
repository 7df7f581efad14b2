#include "sim_clients/mujoco_arm/arm_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"
#include "core/random.h"
#include "sim_clients/mujoco_arm/predicates.h"
#include "sim_clients/mujoco_arm/scene_xml.h"

namespace anyact::sim::arm {
namespace {

using core::Fnv;
using core::Uniform;

// LIBERO's On-regions are surfaces (the object stands on their top face); the others are
// containers (it sits on their floor).
bool IsSurface(const std::string& site) {
  for (const char* suffix : {"_top_side", "_cook_region", "_top_region"}) {
    const std::string s = suffix;
    if (site.size() >= s.size() && site.compare(site.size() - s.size(), s.size(), s) == 0) {
      // A drawer's region is "<cabinet>_top_region" too: only racks and stoves count here.
      if (s == "_top_region" && site.find("cabinet") != std::string::npos) return false;
      return true;
    }
  }
  return site.rfind("main_table_", 0) == 0 || site.rfind("living_room_table_", 0) == 0;
}

}  // namespace

std::string TaskObjectsXml(const TaskSpec& task) {
  std::string xml;
  int parked = 0;
  for (const TaskObject& t : task.objects) {
    SceneObject o = t.object;
    if (IsMovable(o.kind)) o.pos = {3.0 + 0.5 * parked++, 3.0, 1.0};
    xml += ObjectXml(o);
  }
  for (const TableRegion& r : task.regions) {
    xml += fmt::format(
        R"(<site name="{}" type="box" pos="{} {} -0.01" size="{} {} 0.01" rgba="0 1 0 0"/>)",
        r.name, r.x, r.y, r.hx, r.hy);
  }
  return xml;
}

ArmScene::ArmScene(const ArmDesign& design, const TaskSpec& task)
    : task_(task), robot_(design, TaskObjectsXml(task)) {
  Reset(0);
}

int ArmScene::Body(const std::string& name) const {
  const int id = mj_name2id(robot_.model(), mjOBJ_BODY, name.c_str());
  if (id < 0) throw core::ConfigError(task_.name, "body", name, "not in the scene");
  return id;
}
int ArmScene::Site(const std::string& name) const {
  const int id = mj_name2id(robot_.model(), mjOBJ_SITE, name.c_str());
  if (id < 0) throw core::ConfigError(task_.name, "site", name, "not in the scene");
  return id;
}
int ArmScene::Joint(const std::string& name) const {
  const int id = mj_name2id(robot_.model(), mjOBJ_JOINT, name.c_str());
  if (id < 0) throw core::ConfigError(task_.name, "joint", name, "not in the scene");
  return id;
}
bool ArmScene::IsObject(const std::string& name) const {
  for (const TaskObject& t : task_.objects) {
    if (t.object.name == name) return true;
  }
  return false;
}
const SceneObject& ArmScene::Object(const std::string& name) const {
  for (const TaskObject& t : task_.objects) {
    if (t.object.name == name) return t.object;
  }
  throw core::ConfigError(task_.name, "object", name, "not in the task");
}

std::array<double, 3> ArmScene::BodyPosition(int body) const {
  const double* p = robot_.data()->xpos + 3 * body;
  return {p[0], p[1], p[2]};
}
double ArmScene::BodyYaw(int body) const {
  const double* m = robot_.data()->xmat + 9 * body;
  return std::atan2(m[3], m[0]);
}
std::array<double, 3> ArmScene::SitePosition(int site) const {
  const double* p = robot_.data()->site_xpos + 3 * site;
  return {p[0], p[1], p[2]};
}
std::array<double, 3> ArmScene::SiteSize(int site) const {
  const double* s = robot_.model()->site_size + 3 * site;
  return {s[0], s[1], s[2]};
}

void ArmScene::Place(const TaskObject& t, const Placement& p, uint64_t* rng) {
  const SceneObject& o = t.object;
  const mjModel* m = robot_.model();
  mjData* d = robot_.data();
  double x = 0, y = 0, z = 0;
  const double yaw = Uniform(rng, p.yaw0, p.yaw1);
  switch (p.kind) {
    case Placement::kTable: {
      // Rejection sampling keeps footprints of table objects apart.
      for (int attempt = 0; attempt < 200; ++attempt) {
        x = Uniform(rng, p.x0, p.x1);
        y = Uniform(rng, p.y0, p.y1);
        bool clear = true;
        for (const TaskObject& other : task_.objects) {
          if (&other == &t) break;
          if (!IsMovable(other.object.kind)) {
            // Clear of the fixture's footprint, grown by the object's radius.
            const auto h = FixtureHalfExtent(other.object);
            const double r = FootprintRadius(o) + 0.005;
            const double dx = std::max(0.0, std::abs(x - other.object.pos[0]) - h[0]);
            const double dy = std::max(0.0, std::abs(y - other.object.pos[1]) - h[1]);
            clear &= std::hypot(dx, dy) > r;
            continue;
          }
          if (other.placement.kind != Placement::kTable) continue;
          const auto q = BodyPosition(Body(other.object.name));
          clear &= std::hypot(q[0] - x, q[1] - y) >
                   FootprintRadius(o) + FootprintRadius(other.object) + 0.005;
        }
        if (clear) break;
      }
      z = kTableTop + OriginAboveBottom(o);
      break;
    }
    case Placement::kOnObject: {
      const SceneObject& support = Object(p.ref);
      const auto q = BodyPosition(Body(p.ref));
      x = q[0] + Uniform(rng, p.x0, p.x1);
      y = q[1] + Uniform(rng, p.y0, p.y1);
      z = q[2] - OriginAboveBottom(support) + ObjectHeight(support) + OriginAboveBottom(o);
      break;
    }
    case Placement::kInRegion: {
      const int site = Site(p.ref);
      const auto c = SitePosition(site);
      const auto s = SiteSize(site);
      x = c[0] + Uniform(rng, p.x0, p.x1);
      y = c[1] + Uniform(rng, p.y0, p.y1);
      z = (IsSurface(p.ref) ? c[2] + s[2] : c[2] - s[2]) + OriginAboveBottom(o);
      break;
    }
  }
  const int joint = Joint(o.name);
  double* q = d->qpos + m->jnt_qposadr[joint];
  q[0] = x, q[1] = y, q[2] = z + 0.002;  // 2 mm above its support; the settle steps drop it
  q[3] = std::cos(yaw / 2), q[4] = 0, q[5] = 0, q[6] = std::sin(yaw / 2);
  mj_forward(m, d);
  core::LogDebug("scene: {} at {:.3f} {:.3f} {:.3f} yaw {:.2f}", o.name, x, y, z, yaw);
}

void ArmScene::Reset(int index) {
  robot_.Reset();
  const mjModel* m = robot_.model();
  mjData* d = robot_.data();
  for (const auto& [name, value] : task_.initial_joints) {
    d->qpos[m->jnt_qposadr[Joint(name)]] = value;
  }
  mj_forward(m, d);
  uint64_t rng = Fnv(task_.suite.data(), task_.suite.size());
  rng = Fnv(&task_.id, sizeof task_.id, rng);
  rng = Fnv(&index, sizeof index, rng);
  // Each shuffle group's regions go to its members in a permutation drawn for this state.
  std::vector<Placement> placements;
  for (const TaskObject& t : task_.objects) placements.push_back(t.placement);
  std::map<int, std::vector<size_t>> groups;
  for (size_t i = 0; i < placements.size(); ++i) {
    if (placements[i].shuffle_group > 0) groups[placements[i].shuffle_group].push_back(i);
  }
  for (const auto& [group, members] : groups) {
    std::vector<size_t> order = members;
    for (size_t k = order.size(); k > 1; --k) {
      const auto j = static_cast<size_t>(Uniform(&rng, 0, static_cast<double>(k)));
      std::swap(order[k - 1], order[std::min(j, k - 1)]);
    }
    for (size_t k = 0; k < members.size(); ++k) {
      placements[members[k]] = task_.objects[order[k]].placement;
    }
  }
  for (size_t i = 0; i < task_.objects.size(); ++i) {
    if (IsMovable(task_.objects[i].object.kind)) Place(task_.objects[i], placements[i], &rng);
  }
}

bool ArmScene::Holds(const Predicate& p) const {
  const mjModel* m = robot_.model();
  const mjData* d = robot_.data();
  // A region's parent must be touched when it is a container object (the basket, the caddy);
  // LIBERO's drawer and table regions are bare sites.
  auto parent = [&](int site) {
    const int body = m->site_bodyid[site];
    const std::string name = mj_id2name(m, mjOBJ_SITE, site);
    const bool container = name.find("_contain_region") != std::string::npos;
    const bool surface = IsSurface(name) && body != 0;
    return container || surface ? body : -1;
  };
  switch (p.kind) {
    case Predicate::kOn:
      if (IsObject(p.b)) return OnObject(m, d, Body(p.a), Body(p.b));
      return OnRegion(m, d, Body(p.a), Site(p.b), parent(Site(p.b)));
    case Predicate::kIn:
      return InRegion(m, d, Body(p.a), Site(p.b), parent(Site(p.b)));
    case Predicate::kOpen:
      return IsOpen(m, d, DrawerArticulation(Joint(p.a + "_slide")));
    case Predicate::kClose:
      return IsClosed(m, d, DrawerArticulation(Joint(p.a + "_slide")));
    case Predicate::kTurnOn:
      return IsTurnedOn(m, d, Joint(p.a + "_knob"));
    case Predicate::kTurnOff:
      return IsTurnedOff(m, d, Joint(p.a + "_knob"));
  }
  return false;
}

bool ArmScene::Success() const {
  for (const Predicate& p : task_.goal) {
    if (!Holds(p)) return false;
  }
  return true;
}

uint64_t ArmScene::StateHash() const {
  const mjModel* m = robot_.model();
  const mjData* d = robot_.data();
  uint64_t h = Fnv(d->qpos, sizeof(double) * m->nq);
  return Fnv(d->qvel, sizeof(double) * m->nv, h);
}

}  // namespace anyact::sim::arm
