#pragma once
// The agent in a Box2D world built from a floor plan: a circle of radius 0.1 m that collides and
// slides along walls and furniture. Actions as VLN-CE's: STOP, MOVE_FORWARD 0.25 m, TURN_LEFT and
// TURN_RIGHT 15 degrees. Deterministic: the same plan, start and actions give the same poses.

#include <cstdint>
#include <memory>
#include <vector>

#include "sim_clients/planar_nav/floor_plan.h"
#include "sim_clients/planar_nav/geometry.h"

class b2World;
class b2Body;

namespace anyact::sim::nav {

// Actions per second: the rate at which frames are recorded and the agent is driven.
inline constexpr int kControlRateHz = 5;

// Action ids as habitat's HabitatSimActions.
enum class Action : int { kStop = 0, kMoveForward = 1, kTurnLeft = 2, kTurnRight = 3 };

struct WorldParams {
  double agent_radius = 0.1;   // metres
  double forward_step = 0.25;  // metres
  double turn_angle = 15.0;    // degrees
  int substeps = 10;           // physics steps per forward move
};

// What a ray from the agent's eye hit, nearest first.
struct RayHit {
  double distance = 0;  // metres along the ray
  double height = 0;    // metres: the wall's or furniture's top
  Rgb colour;
  Vec2 normal;
  int furniture = -1;  // index into FloorPlan::furniture, -1 for a wall
};

class World {
 public:
  explicit World(const FloorPlan& plan, const WorldParams& params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  void Reset(const Pose& start);
  // Applies one action; returns true when a forward move was blocked or deflected.
  bool Step(Action action);
  // A velocity-commanded base's move instead of VLN-CE's actions: `seconds` at `linear` m/s
  // along the heading while turning at `angular` rad/s, in substeps of the physics, sliding
  // along what it touches. Returns true when it covered less than 98% of linear x seconds.
  bool Drive(double linear, double angular, double seconds);
  Pose pose() const;
  const FloorPlan& plan() const { return plan_; }
  const WorldParams& params() const { return params_; }
  double wall_height() const { return wall_height_; }

  // Every surface a ray from origin along yaw crosses within max_distance, nearest first.
  void CastRay(Vec2 origin, double yaw, double max_distance, std::vector<RayHit>* hits) const;
  // True when a disc of the agent's radius at p overlaps no wall or furniture.
  bool IsFree(Vec2 p, double clearance = 0) const;
  // An FNV-1a hash of the agent's exact pose bits, for determinism tests.
  uint64_t StateHash() const;

 private:
  FloorPlan plan_;
  WorldParams params_;
  double wall_height_ = 2.5;
  std::unique_ptr<b2World> world_;
  b2Body* agent_ = nullptr;
  double yaw_ = 0;
};

}  // namespace anyact::sim::nav
