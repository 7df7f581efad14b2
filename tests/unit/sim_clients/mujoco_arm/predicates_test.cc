// LIBERO's predicates, each with true and false cases built in code.

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/mujoco_model.h"
#include "sim_clients/mujoco_arm/predicates.h"

namespace anyact::sim::arm {
namespace {

// A table top at z = 0, a plate, a cube, a region on the table, a basket, a drawer and a knob.
constexpr char kScene[] = R"(
<mujoco>
  <compiler autolimits="true"/>
  <worldbody>
    <body name="table"><geom type="box" size="0.5 0.5 0.05" pos="0 0 -0.05"/>
      <site name="region" pos="0.3 0.3 0.0" size="0.1 0.1 0.01" type="box"/>
    </body>
    <body name="plate" pos="0 0 0.005"><geom type="cylinder" size="0.08 0.005"/></body>
    <body name="cube"><freejoint/><geom type="box" size="0.02 0.02 0.02"/></body>
    <body name="basket" pos="-0.3 0.3 0.0">
      <geom type="box" size="0.1 0.1 0.005" pos="0 0 0.005"/>
      <site name="basket_inside" pos="0 0 0.06" size="0.09 0.09 0.05" type="box"/>
    </body>
    <body name="cabinet" pos="-0.3 -0.3 0.2">
      <body name="drawer"><joint name="drawer" type="slide" axis="1 0 0" range="-0.16 0"/>
        <geom type="box" size="0.1 0.1 0.05"/></body>
    </body>
    <body name="stove" pos="0.3 -0.3 0.05">
      <body name="knob"><joint name="knob" type="hinge" axis="0 1 0" range="-0.5 2.1"/>
        <geom type="cylinder" size="0.02 0.01"/></body>
    </body>
  </worldbody>
</mujoco>)";

class PredicatesTest : public ::testing::Test {
 protected:
  PredicatesTest()
      : model_(LoadModelFromXml(kScene, "predicates")), data_(mj_makeData(model_.get())) {}

  int Body(const char* name) { return mj_name2id(model_.get(), mjOBJ_BODY, name); }
  int Site(const char* name) { return mj_name2id(model_.get(), mjOBJ_SITE, name); }
  int Joint(const char* name) { return mj_name2id(model_.get(), mjOBJ_JOINT, name); }
  // Puts the cube's origin at (x, y, z) and runs collision detection.
  void PlaceCube(double x, double y, double z) {
    double* q = data_->qpos + model_->jnt_qposadr[model_->body_jntadr[Body("cube")]];
    q[0] = x, q[1] = y, q[2] = z, q[3] = 1, q[4] = q[5] = q[6] = 0;
    mj_forward(model_.get(), data_.get());
  }
  void SetJoint(const char* name, double value) {
    data_->qpos[model_->jnt_qposadr[Joint(name)]] = value;
    mj_forward(model_.get(), data_.get());
  }
  const mjModel* m() { return model_.get(); }
  const mjData* d() { return data_.get(); }

  ModelPtr model_;
  DataPtr data_;
};

TEST_F(PredicatesTest, OnAnObjectNeedsContactAndThreeCentimetresInXy) {
  PlaceCube(0.01, 0.01, 0.0299);  // resting on the plate (its top at 0.01), 1.4 cm off centre
  EXPECT_TRUE(OnObject(m(), d(), Body("cube"), Body("plate")));
  PlaceCube(0.01, 0.01, 0.05);  // 2 cm above it: no contact
  EXPECT_FALSE(OnObject(m(), d(), Body("cube"), Body("plate")));
  PlaceCube(0.04, 0.0, 0.0299);  // touching, but 4 cm off in xy
  EXPECT_FALSE(OnObject(m(), d(), Body("cube"), Body("plate")));
  PlaceCube(0.01, 0.01, 0.0299);
  EXPECT_FALSE(OnObject(m(), d(), Body("plate"), Body("cube")));  // the plate is below the cube
}

TEST_F(PredicatesTest, OnARegionIsABoxAboveItsSiteAndContactWithItsParent) {
  PlaceCube(0.3, 0.3, 0.0199);  // on the table inside the region: 2 cm above the site, size_z 1 cm
  EXPECT_TRUE(OnRegion(m(), d(), Body("cube"), Site("region"), Body("table")));
  PlaceCube(0.45, 0.3, 0.0199);  // on the table but 15 cm from the centre: outside x
  EXPECT_FALSE(OnRegion(m(), d(), Body("cube"), Site("region"), Body("table")));
  PlaceCube(0.3, 0.3, 0.08);  // above the region, floating: no contact with the table
  EXPECT_FALSE(OnRegion(m(), d(), Body("cube"), Site("region"), Body("table")));
  EXPECT_TRUE(OnRegion(m(), d(), Body("cube"), Site("region"), -1));  // no parent: geometry only
  PlaceCube(0.3, 0.3, 0.2);  // beyond 10 cm over the top face
  EXPECT_FALSE(OnRegion(m(), d(), Body("cube"), Site("region"), -1));
}

TEST_F(PredicatesTest, InAContainerNeedsTheBoxAndContact) {
  PlaceCube(-0.3, 0.3, 0.0299);  // resting on the basket's floor (top at 0.01)
  EXPECT_TRUE(InRegion(m(), d(), Body("cube"), Site("basket_inside"), Body("basket")));
  PlaceCube(-0.3, 0.3, 0.2);  // above the basket
  EXPECT_FALSE(InRegion(m(), d(), Body("cube"), Site("basket_inside"), Body("basket")));
  PlaceCube(-0.3, 0.3, 0.06);  // inside the box but floating: no contact with the basket
  EXPECT_FALSE(InRegion(m(), d(), Body("cube"), Site("basket_inside"), Body("basket")));
  EXPECT_TRUE(InRegion(m(), d(), Body("cube"), Site("basket_inside"), -1));  // a site region
}

TEST_F(PredicatesTest, DrawersOpenBelowMinusFourteenCentimetresAndCloseAboveZero) {
  const Articulation drawer = DrawerArticulation(Joint("drawer"));
  SetJoint("drawer", -0.15);
  EXPECT_TRUE(IsOpen(m(), d(), drawer));
  EXPECT_FALSE(IsClosed(m(), d(), drawer));
  SetJoint("drawer", -0.05);  // ajar: neither
  EXPECT_FALSE(IsOpen(m(), d(), drawer));
  EXPECT_FALSE(IsClosed(m(), d(), drawer));
  SetJoint("drawer", 0.001);
  EXPECT_TRUE(IsClosed(m(), d(), drawer));
  EXPECT_FALSE(IsOpen(m(), d(), drawer));
}

TEST_F(PredicatesTest, DoorsOpenBelowMinusOnePointThreeRadians) {
  // The same thresholds logic on a hinge: LIBERO's microwave door.
  const Articulation door = DoorArticulation(Joint("knob"));
  SetJoint("knob", -1.4);
  EXPECT_TRUE(IsOpen(m(), d(), door));
  SetJoint("knob", 0.0);
  EXPECT_TRUE(IsClosed(m(), d(), door));
}

TEST_F(PredicatesTest, KnobsTurnOnFromHalfARadian) {
  SetJoint("knob", 0.6);
  EXPECT_TRUE(IsTurnedOn(m(), d(), Joint("knob")));
  EXPECT_FALSE(IsTurnedOff(m(), d(), Joint("knob")));
  SetJoint("knob", 0.3);
  EXPECT_FALSE(IsTurnedOn(m(), d(), Joint("knob")));
  EXPECT_FALSE(IsTurnedOff(m(), d(), Joint("knob")));
  SetJoint("knob", -0.1);
  EXPECT_TRUE(IsTurnedOff(m(), d(), Joint("knob")));
}

}  // namespace
}  // namespace anyact::sim::arm
