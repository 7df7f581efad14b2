#pragma once
// LIBERO's success predicates with its exact semantics (see shared/notes/benchmarks-reference.md
// section 1.5): positions are body origins, On between objects needs contact and a 3 cm xy
// match, regions are sites whose size is the half-extent of their box, and articulated objects
// are open or closed by joint thresholds.

#include <mujoco/mujoco.h>

namespace anyact::sim::arm {

// Any contact between a geom of body a and a geom of body b.
bool InContact(const mjModel* m, const mjData* d, int body_a, int body_b);

// On(a, b) for two objects: z_b <= z_a, a touches b, and their origins are within 3 cm in xy.
bool OnObject(const mjModel* m, const mjData* d, int body_a, int body_b);
// On(a, region): a's origin in the region's frame lies over its box (z between size_z - 5 mm
// and size_z + 10 cm above the site), and a touches the region's parent body (-1: no parent).
bool OnRegion(const mjModel* m, const mjData* d, int body_a, int site, int parent_body);
// In(a, region): a's origin inside the region's box grown 1 cm downwards; with a parent body
// (a container), a must also touch it.
bool InRegion(const mjModel* m, const mjData* d, int body_a, int site, int parent_body);

// Open / closed by a joint's position, LIBERO's thresholds by kind of articulation.
struct Articulation {
  int joint = -1;
  bool opens_negative = true;  // drawers and doors whose qpos goes negative when opening
  double open_threshold = 0;   // open beyond this (below it if opens_negative)
  double close_threshold = 0;  // closed beyond this on the other side
};
// LIBERO's cabinet drawers: open if qpos < -0.14, closed if qpos > 0.0.
Articulation DrawerArticulation(int joint);
// LIBERO's microwave door: open if qpos < -1.3 rad, closed if qpos > -0.005.
Articulation DoorArticulation(int joint);
bool IsOpen(const mjModel* m, const mjData* d, const Articulation& a);
bool IsClosed(const mjModel* m, const mjData* d, const Articulation& a);

// LIBERO's stove knob: on if qpos >= 0.5, off if qpos < 0.
bool IsTurnedOn(const mjModel* m, const mjData* d, int knob_joint);
bool IsTurnedOff(const mjModel* m, const mjData* d, int knob_joint);

}  // namespace anyact::sim::arm
