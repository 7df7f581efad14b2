#pragma once
// A LIBERO-like task as data: its objects and where they start, its goal (a conjunction of
// LIBERO's predicates) and the plan the scripted expert follows. Suites are lists of tasks, one
// file each (suite_*.cc), registered in suites.cc.

#include <string>
#include <vector>

#include "sim_clients/mujoco_arm/scene_objects.h"

namespace anyact::sim::arm {

// Where a movable object starts: uniformly in a table rectangle with a yaw range, or on top of
// another object, or inside a region site (a drawer, the basket).
struct Placement {
  enum Kind { kTable, kOnObject, kInRegion } kind = kTable;
  std::string ref;                        // object (kOnObject) or site (kInRegion)
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // kTable: metres, table frame; else a jitter box
  double yaw0 = 0, yaw1 = 0;
  // kTable objects of one group (> 0) trade regions per initial state, so where an object starts
  // says nothing about which one the instruction names.
  int shuffle_group = 0;
};

struct TaskObject {
  SceneObject object;
  Placement placement;  // unused for fixtures
};

// One atom of the goal, with LIBERO's names: On(a, b) for objects or region sites, In(a, site),
// Open/Close(drawer region), TurnOn/TurnOff(stove).
struct Predicate {
  enum Kind { kOn, kIn, kOpen, kClose, kTurnOn, kTurnOff } kind = kOn;
  std::string a, b;  // a: object or fixture part; b: object or region site
};

// One step of the scripted expert's plan.
struct Skill {
  enum Kind {
    kPickPlace,    // grasp `object`, put it on `target` (object or region site)
    kOpenDrawer,   // hook the handle of drawer `object` and pull it open
    kCloseDrawer,  // push drawer `object` shut
    kTurnOnStove,  // push the knob lever of stove `object` round
    kPush,         // push `object` (on the table) into region `target`
  } kind = kPickPlace;
  std::string object, target;
  double dx = 0, dy = 0;  // offset of the place point from the target's centre
};

// A named region on the table (LIBERO's main_table_*_region), a site of the world body.
struct TableRegion {
  std::string name;
  double x = 0, y = 0, hx = 0.05, hy = 0.05;
};

struct TaskSpec {
  std::string suite;        // "spatial", "object", "goal", "long"
  int id = 0;               // in the suite, 0..9
  std::string name;         // LIBERO's file name, e.g. pick_up_the_black_bowl_..._on_the_plate
  std::string instruction;  // LIBERO's evaluation prompt, adapted to our objects
  std::vector<TaskObject> objects;
  std::vector<TableRegion> regions;
  std::vector<Predicate> goal;  // all must hold
  std::vector<Skill> plan;
  // Joint positions at the start other than zero (an open drawer, a stove already on).
  std::vector<std::pair<std::string, double>> initial_joints;
};

}  // namespace anyact::sim::arm
