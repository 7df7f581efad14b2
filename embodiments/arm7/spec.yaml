# The 7-DoF arm of sim_clients/mujoco_arm (Panda-like), with LIBERO's action convention.
name: arm7
kind: arm
pretraining: true
actions_recorded: true
joints: 7
action_space:
  type: delta_pose            # robosuite OSC_POSE: dpos(3), axis-angle(3), gripper
  dim: 7
  position_scale_m: 0.05
  rotation_scale_rad: 0.5
  gripper: [-1 open, +1 closed]
control_rate_hz: 20
camera:
  name: agentview             # in front of the table, facing the robot
  width: 128
  height: 128
proprio_dim: 8                # gripper position, axis-angle, two finger slides
