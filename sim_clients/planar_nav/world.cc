#include "sim_clients/planar_nav/world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <box2d/box2d.h>

#include "core/random.h"

namespace anyact::sim::nav {
namespace {

constexpr double kWallThickness = 0.1;  // metres; thick enough that no substep tunnels through
constexpr float kSubstepSeconds = 1.0f / 40.0f;

// What a fixture is, kept in its user data: 0 for walls, furniture index + 1 otherwise.
uintptr_t Tag(int furniture) { return static_cast<uintptr_t>(furniture + 1); }

class AllHits : public b2RayCastCallback {
 public:
  AllHits(const World& w, Vec2 o, double max) : world_(w), origin_(o), max_(max) {}
  float ReportFixture(b2Fixture* f, const b2Vec2& p, const b2Vec2& n, float) override {
    if (f->GetBody()->GetType() != b2_staticBody) return -1;  // skip the agent itself
    RayHit h;
    h.distance = Distance(origin_, {p.x, p.y});
    h.normal = {n.x, n.y};
    const int idx = static_cast<int>(f->GetUserData().pointer) - 1;
    h.furniture = idx;
    if (idx >= 0) {
      const Furniture& fu = world_.plan().furniture[idx];
      h.height = fu.height;
      h.colour = fu.colour;
    } else {
      h.height = world_.wall_height();
      h.colour = wall_colour_;
    }
    if (h.distance <= max_) hits.push_back(h);
    return 1;  // keep going: low furniture does not hide the wall behind it
  }
  void set_wall_colour(Rgb c) { wall_colour_ = c; }
  std::vector<RayHit> hits;

 private:
  const World& world_;
  Vec2 origin_;
  double max_;
  Rgb wall_colour_;
};

}  // namespace

World::World(const FloorPlan& plan, const WorldParams& params)
    : plan_(plan), params_(params), world_(std::make_unique<b2World>(b2Vec2(0, 0))) {
  b2BodyDef ground_def;
  b2Body* ground = world_->CreateBody(&ground_def);
  for (const Wall& w : plan_.walls) {
    const Vec2 c = (w.a + w.b) * 0.5;
    const double len = Distance(w.a, w.b);
    b2PolygonShape box;
    const bool horizontal = w.a.y == w.b.y;
    const float hx =
        static_cast<float>(horizontal ? len / 2 + kWallThickness / 2 : kWallThickness / 2);
    const float hy =
        static_cast<float>(horizontal ? kWallThickness / 2 : len / 2 + kWallThickness / 2);
    box.SetAsBox(hx, hy, b2Vec2(static_cast<float>(c.x), static_cast<float>(c.y)), 0);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = 0;  // slide along walls, as habitat's ALLOW_SLIDING
    fd.userData.pointer = Tag(-1);
    ground->CreateFixture(&fd);
  }
  for (size_t i = 0; i < plan_.furniture.size(); ++i) {
    const Furniture& f = plan_.furniture[i];
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(f.half_size.x), static_cast<float>(f.half_size.y),
                 b2Vec2(static_cast<float>(f.center.x), static_cast<float>(f.center.y)), 0);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = 0;
    fd.userData.pointer = Tag(static_cast<int>(i));
    ground->CreateFixture(&fd);
  }
  b2BodyDef agent_def;
  agent_def.type = b2_dynamicBody;
  agent_def.fixedRotation = true;
  agent_def.bullet = true;
  agent_ = world_->CreateBody(&agent_def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(params_.agent_radius);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = 1;
  fd.friction = 0;
  fd.restitution = 0;
  agent_->CreateFixture(&fd);
}

World::~World() = default;

void World::Reset(const Pose& start) {
  agent_->SetTransform(
      b2Vec2(static_cast<float>(start.position.x), static_cast<float>(start.position.y)), 0);
  agent_->SetLinearVelocity(b2Vec2(0, 0));
  yaw_ = start.yaw;
}

bool World::Step(Action action) {
  const double turn = params_.turn_angle * std::numbers::pi / 180.0;
  switch (action) {
    case Action::kStop:
      return false;
    case Action::kTurnLeft:
      yaw_ = std::remainder(yaw_ + turn, 2 * std::numbers::pi);
      return false;
    case Action::kTurnRight:
      yaw_ = std::remainder(yaw_ - turn, 2 * std::numbers::pi);
      return false;
    case Action::kMoveForward:
      break;
  }
  // Drive the body at the speed that covers the step in the substeps; contacts make it slide.
  const b2Vec2 start = agent_->GetPosition();
  const Vec2 dir = FromAngle(yaw_);
  const double speed = params_.forward_step / (params_.substeps * kSubstepSeconds);
  const b2Vec2 v(static_cast<float>(dir.x * speed), static_cast<float>(dir.y * speed));
  for (int i = 0; i < params_.substeps; ++i) {
    agent_->SetLinearVelocity(v);
    world_->Step(kSubstepSeconds, 8, 3);
  }
  agent_->SetLinearVelocity(b2Vec2(0, 0));
  const b2Vec2 end = agent_->GetPosition();
  const double moved = b2Distance(start, end);
  return moved < params_.forward_step * 0.98;
}

bool World::Drive(double linear, double angular, double seconds) {
  const int substeps = std::max(1, static_cast<int>(std::lround(seconds / kSubstepSeconds)));
  const double dt = seconds / substeps;
  const b2Vec2 start = agent_->GetPosition();
  for (int i = 0; i < substeps; ++i) {
    yaw_ = std::remainder(yaw_ + angular * dt, 2 * std::numbers::pi);
    const Vec2 dir = FromAngle(yaw_);
    agent_->SetLinearVelocity(
        b2Vec2(static_cast<float>(dir.x * linear), static_cast<float>(dir.y * linear)));
    world_->Step(static_cast<float>(dt), 8, 3);
  }
  agent_->SetLinearVelocity(b2Vec2(0, 0));
  const double wanted = std::abs(linear) * seconds;
  // The straight distance of a turning move is shorter than its arc; compare with the chord.
  const double turned = std::abs(angular) * seconds;
  const double chord = turned > 1e-6 ? wanted * std::sin(turned / 2) / (turned / 2) : wanted;
  return wanted > 1e-6 && b2Distance(start, agent_->GetPosition()) < chord * 0.98;
}

Pose World::pose() const {
  const b2Vec2 p = agent_->GetPosition();
  return {{p.x, p.y}, yaw_};
}

void World::CastRay(Vec2 origin, double yaw, double max_distance, std::vector<RayHit>* hits) const {
  AllHits cb(*this, origin, max_distance);
  cb.set_wall_colour(plan_.walls.empty() ? Rgb{} : plan_.walls.front().colour);
  const Vec2 end = origin + FromAngle(yaw) * max_distance;
  world_->RayCast(&cb, b2Vec2(static_cast<float>(origin.x), static_cast<float>(origin.y)),
                  b2Vec2(static_cast<float>(end.x), static_cast<float>(end.y)));
  std::sort(cb.hits.begin(), cb.hits.end(),
            [](const RayHit& a, const RayHit& b) { return a.distance < b.distance; });
  *hits = std::move(cb.hits);
}

bool World::IsFree(Vec2 p, double clearance) const {
  const double r = params_.agent_radius + clearance;
  for (const Wall& w : plan_.walls) {
    if (SegmentDistance(p, w.a, w.b) < r + kWallThickness / 2) return false;
  }
  for (const Furniture& f : plan_.furniture) {
    const double dx = std::max(std::abs(p.x - f.center.x) - f.half_size.x, 0.0);
    const double dy = std::max(std::abs(p.y - f.center.y) - f.half_size.y, 0.0);
    if (std::hypot(dx, dy) < r) return false;
  }
  return plan_.RoomAt(p) >= 0;
}

uint64_t World::StateHash() const {
  const b2Vec2 p = agent_->GetPosition();
  const double values[3] = {p.x, p.y, yaw_};
  return core::Fnv(values, sizeof(values));
}

}  // namespace anyact::sim::nav
