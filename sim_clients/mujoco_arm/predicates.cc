#include "sim_clients/mujoco_arm/predicates.h"

#include <cmath>

namespace anyact::sim::arm {
namespace {

constexpr double kOnXy = 0.03;          // metres: On(obj, obj) needs the origins this close in xy
constexpr double kRegionBelow = 0.005;  // metres under the region's top face still counted as on
constexpr double kRegionAbove = 0.10;   // metres above it
constexpr double kInGrowDown = 0.01;    // In(): the box reaches this far lower

// LIBERO's delta = R_site (p_a - p_site), with R_site as MuJoCo's row-major site_xmat. (For the
// yaw-free regions of the suites this is the offset in the site's frame.)
void InSiteFrame(const mjData* d, int body, int site, double out[3]) {
  double rel[3];
  for (int i = 0; i < 3; ++i) rel[i] = d->xpos[3 * body + i] - d->site_xpos[3 * site + i];
  mju_mulMatVec(out, d->site_xmat + 9 * site, rel, 3, 3);
}

double Qpos(const mjModel* m, const mjData* d, int joint) { return d->qpos[m->jnt_qposadr[joint]]; }

}  // namespace

bool InContact(const mjModel* m, const mjData* d, int body_a, int body_b) {
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1], b2 = m->geom_bodyid[d->contact[i].geom2];
    if ((b1 == body_a && b2 == body_b) || (b1 == body_b && b2 == body_a)) return true;
  }
  return false;
}

bool OnObject(const mjModel* m, const mjData* d, int body_a, int body_b) {
  const double* a = d->xpos + 3 * body_a;
  const double* b = d->xpos + 3 * body_b;
  return b[2] <= a[2] && InContact(m, d, body_a, body_b) &&
         std::hypot(a[0] - b[0], a[1] - b[1]) < kOnXy;
}

bool OnRegion(const mjModel* m, const mjData* d, int body_a, int site, int parent_body) {
  double p[3];
  InSiteFrame(d, body_a, site, p);
  const double* size = m->site_size + 3 * site;
  const bool over = p[2] > size[2] - kRegionBelow && p[2] < size[2] + kRegionAbove &&
                    std::abs(p[0]) < size[0] && std::abs(p[1]) < size[1];
  return over && (parent_body < 0 || InContact(m, d, body_a, parent_body));
}

bool InRegion(const mjModel* m, const mjData* d, int body_a, int site, int parent_body) {
  // LIBERO's in_box: world-axis bounds p_site +- |R_site size|, the bottom lowered by 1 cm.
  double extent[3];
  mju_mulMatVec(extent, d->site_xmat + 9 * site, m->site_size + 3 * site, 3, 3);
  const double* a = d->xpos + 3 * body_a;
  const double* s = d->site_xpos + 3 * site;
  for (int i = 0; i < 3; ++i) {
    const double lo = s[i] - std::abs(extent[i]) - (i == 2 ? kInGrowDown : 0.0);
    const double hi = s[i] + std::abs(extent[i]);
    if (!(a[i] > lo && a[i] < hi)) return false;
  }
  return parent_body < 0 || InContact(m, d, body_a, parent_body);
}

Articulation DrawerArticulation(int joint) { return {joint, true, -0.14, 0.0}; }
Articulation DoorArticulation(int joint) { return {joint, true, -1.3, -0.005}; }

bool IsOpen(const mjModel* m, const mjData* d, const Articulation& a) {
  const double q = Qpos(m, d, a.joint);
  return a.opens_negative ? q < a.open_threshold : q > a.open_threshold;
}

bool IsClosed(const mjModel* m, const mjData* d, const Articulation& a) {
  const double q = Qpos(m, d, a.joint);
  return a.opens_negative ? q > a.close_threshold : q < a.close_threshold;
}

bool IsTurnedOn(const mjModel* m, const mjData* d, int knob_joint) {
  return Qpos(m, d, knob_joint) >= 0.5;
}

bool IsTurnedOff(const mjModel* m, const mjData* d, int knob_joint) {
  return Qpos(m, d, knob_joint) < 0.0;
}

}  // namespace anyact::sim::arm
