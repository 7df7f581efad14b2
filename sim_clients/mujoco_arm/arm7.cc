#include "sim_clients/mujoco_arm/arm7.h"

namespace anyact::sim::arm {

std::string Arm7Xml(const std::string& objects) {
  // Links along each body's z; pitch joints (y) bend the arm, roll joints (z) twist it.
  return R"(
<mujoco model="arm7">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit"/>
  <visual><global offwidth="224" offheight="224"/><quality shadowsize="1024" offsamples="0"/></visual>
  <default>
    <joint damping="20" armature="0.1"/>
    <geom contype="1" conaffinity="1" friction="1 0.005 0.0001"/>
    <position kp="600" ctrlrange="-3.1 3.1"/>
    <default class="link"><geom type="capsule" size="0.04" rgba="0.85 0.85 0.88 1"/></default>
    <default class="finger"><geom type="box" size="0.008 0.01 0.025" rgba="0.2 0.2 0.2 1" friction="2 0.01 0.0001"/></default>
  </default>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.1" pos="0 0 -0.8" rgba="0.4 0.4 0.4 1"/>
    <geom name="table" type="box" size="0.5 0.6 0.4" pos="0 0 -0.4" rgba="0.6 0.45 0.3 1"/>
    <camera name="agentview" pos="0.75 0 0.85" xyaxes="0 1 0 -0.574 0 0.819" fovy="65"/>
    <body name="base" pos="-0.55 0 0">
      <geom type="cylinder" size="0.07 0.05" pos="0 0 0.05" rgba="0.3 0.3 0.3 1"/>
      <body name="l1" pos="0 0 0.1">
        <joint name="j1" axis="0 0 1" range="-2.9 2.9"/>
        <geom class="link" fromto="0 0 0 0 0 0.23"/>
        <body name="l2" pos="0 0 0.23">
          <joint name="j2" axis="0 1 0" range="-1.76 1.76"/>
          <geom class="link" fromto="0 0 0 0 0 0.32"/>
          <body name="l3" pos="0 0 0.32">
            <joint name="j3" axis="0 0 1" range="-2.9 2.9"/>
            <geom type="sphere" size="0.045" rgba="0.3 0.3 0.35 1"/>
            <body name="l4">
              <joint name="j4" axis="0 1 0" range="0 2.9"/>
              <geom class="link" size="0.035" fromto="0 0 0 0 0 0.30"/>
              <body name="l5" pos="0 0 0.30">
                <joint name="j5" axis="0 0 1" range="-2.9 2.9"/>
                <geom type="sphere" size="0.04" rgba="0.3 0.3 0.35 1"/>
                <body name="l6">
                  <joint name="j6" axis="0 1 0" range="-1.6 2.4"/>
                  <geom class="link" size="0.03" fromto="0 0 0 0 0 0.08"/>
                  <body name="l7" pos="0 0 0.08">
                    <joint name="j7" axis="0 0 1" range="-2.9 2.9"/>
                    <geom type="box" size="0.02 0.05 0.015" pos="0 0 0.015" rgba="0.9 0.9 0.9 1"/>
                    <site name="grip" pos="0 0 0.085" size="0.005"/>
                    <body name="finger_left" pos="0 0.01 0.06">
                      <joint name="finger_left" type="slide" axis="0 1 0" range="0 0.04" damping="5"/>
                      <geom class="finger"/>
                    </body>
                    <body name="finger_right" pos="0 -0.01 0.06">
                      <joint name="finger_right" type="slide" axis="0 -1 0" range="0 0.04" damping="5"/>
                      <geom class="finger"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
)" + objects +
         R"(
  </worldbody>
  <contact><exclude body1="l7" body2="finger_left"/><exclude body1="l7" body2="finger_right"/></contact>
  <actuator>
    <position name="a1" joint="j1"/><position name="a2" joint="j2"/><position name="a3" joint="j3"/>
    <position name="a4" joint="j4"/><position name="a5" joint="j5"/><position name="a6" joint="j6"/>
    <position name="a7" joint="j7"/>
    <position name="grip_left" joint="finger_left" kp="200" ctrlrange="0 0.04"/>
    <position name="grip_right" joint="finger_right" kp="200" ctrlrange="0 0.04"/>
  </actuator>
</mujoco>
)";
}

}  // namespace anyact::sim::arm
