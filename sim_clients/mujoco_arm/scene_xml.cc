#include "sim_clients/mujoco_arm/scene_xml.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

namespace anyact::sim::arm {
namespace {

// The wrist camera in the hand's frame (z from the palm to the fingertips): 6 cm off the palm
// along x, looking at a point past the fingertips, with the hand's x up in its image.
std::string WristCamera() {
  const double pos[3] = {0.06, 0, -0.01}, target[3] = {0, 0, 0.16};
  double f[3] = {target[0] - pos[0], target[1] - pos[1], target[2] - pos[2]};
  mju_normalize3(f);
  double up[3] = {1, 0, 0};
  const double along = mju_dot3(up, f);
  for (int i = 0; i < 3; ++i) up[i] -= along * f[i];
  mju_normalize3(up);
  double x[3];
  mju_cross(x, f, up);  // the image's right: forward x up (the camera looks along its -z)
  return fmt::format(
      R"(<camera name="{}" pos="{} {} {}" xyaxes="{:.4f} {:.4f} {:.4f} {:.4f} {:.4f} {:.4f}" fovy="75"/>)",
      kWristCamera, pos[0], pos[1], pos[2], x[0], x[1], x[2], up[0], up[1], up[2]);
}

// The gripper: a palm, the grip site at the fingertips and two fingers sliding along its y.
std::string Gripper(const ArmDesign& d) {
  const auto& q = d.hand_quat;
  return fmt::format(R"(
<body name="hand" quat="{} {} {} {}">
  <geom type="box" size="0.015 0.06 0.015" pos="0 0 0.015" rgba="0.9 0.9 0.9 1"/>
  <site name="grip" pos="0 0 0.085" size="0.005" rgba="1 0 0 0"/>
  {}
  <body name="finger_left" pos="0 0.01 0.06">
    <joint name="finger_left" type="slide" axis="0 1 0" range="0 {}" damping="5"/>
    <geom class="finger"/>
  </body>
  <body name="finger_right" pos="0 -0.01 0.06">
    <joint name="finger_right" type="slide" axis="0 -1 0" range="0 {}" damping="5"/>
    <geom class="finger"/>
  </body>
</body>)",
                     q[0], q[1], q[2], q[3], WristCamera(), kFingerOpen, kFingerOpen);
}

}  // namespace

std::string ChainJointName(int i) { return "j" + std::to_string(i + 1); }

std::string SceneXml(const ArmDesign& d, const std::string& objects) {
  std::string chain, close, actuators;
  for (size_t i = 0; i < d.joints.size(); ++i) {
    const ChainJoint& j = d.joints[i];
    const std::string name = ChainJointName(static_cast<int>(i));
    chain += fmt::format(
        "<body name=\"l{}\" pos=\"{} {} {}\"><joint name=\"{}\" type=\"{}\" axis=\"{} {} {}\" "
        "range=\"{} {}\"/>{}\n",
        i + 1, j.body_pos[0], j.body_pos[1], j.body_pos[2], name, j.type, j.axis[0], j.axis[1],
        j.axis[2], j.lower, j.upper,
        // A body without geoms (the hand's slides) still needs mass to move.
        j.geom.empty() ? R"(<inertial pos="0 0 0" mass="0.2" diaginertia="1e-4 1e-4 1e-4"/>)"
                       : j.geom);
    close += "</body>";
    actuators +=
        fmt::format("<position name=\"a{}\" joint=\"{}\" kp=\"{}\" ctrlrange=\"{} {}\"/>\n", i + 1,
                    name, j.kp, j.lower, j.upper);
  }
  // Timestep as LIBERO's robosuite (25 substeps make one 20 Hz control period). Collision bits:
  // 1 objects and the table (touch everything), 2 the robot (not itself), 4 fixture frames and
  // 8 drawers (not each other: the slide joints alone carry the drawers).
  return fmt::format(
      R"(
<mujoco model="{name}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" cone="elliptic" impratio="10"/>
  <size nconmax="400" njmax="2000"/>
  <visual><global offwidth="{size}" offheight="{size}"/><quality shadowsize="1024" offsamples="0"/></visual>
  <default>
    <joint damping="20" armature="0.1"/>
    <geom contype="1" conaffinity="15" friction="1 0.005 0.0001"/>
    <default class="robot">
      <geom contype="2" conaffinity="1"/>
      <default class="finger"><geom type="box" size="0.008 0.01 0.025" rgba="0.2 0.2 0.2 1" friction="2 0.02 0.001" condim="4"/></default>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.1" pos="0 0 -0.8" rgba="0.4 0.4 0.4 1"/>
    <geom name="table" type="box" size="0.5 0.6 0.4" pos="0 0 -0.4" rgba="0.6 0.45 0.3 1" contype="0" conaffinity="0"/>
    <geom name="table_top" type="plane" size="0.5 0.6 0.01" rgba="0 0 0 0"/>
    {camera}
    <body name="base" pos="{bx} {by} {bz}" childclass="robot">
      {base}
      {chain}{gripper}{close}
    </body>
    {objects}
  </worldbody>
  <contact><exclude body1="hand" body2="finger_left"/><exclude body1="hand" body2="finger_right"/></contact>
  <actuator>
    {actuators}
    <position name="grip_left" joint="finger_left" kp="200" ctrlrange="0 {open}"/>
    <position name="grip_right" joint="finger_right" kp="200" ctrlrange="0 {open}"/>
  </actuator>
</mujoco>
)",
      fmt::arg("name", d.name), fmt::arg("camera", d.camera_xml), fmt::arg("bx", d.base_pos[0]),
      fmt::arg("by", d.base_pos[1]), fmt::arg("bz", d.base_pos[2]), fmt::arg("base", d.base_geom),
      fmt::arg("chain", chain), fmt::arg("gripper", Gripper(d)), fmt::arg("close", close),
      fmt::arg("objects", objects), fmt::arg("actuators", actuators), fmt::arg("open", kFingerOpen),
      fmt::arg("size", kMaxImageSize));
}

}  // namespace anyact::sim::arm
