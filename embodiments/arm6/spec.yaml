# The smaller 6-DoF arm (UR-like): delta position and yaw, pointing down, at 10 Hz.
name: arm6
kind: arm
pretraining: true
actions_recorded: true
joints: 6
action_space:
  type: delta_position_yaw    # dpos(3), dyaw, gripper
  dim: 5
  position_scale_m: 0.06
  rotation_scale_rad: 0.4
  gripper: [-1 open, +1 closed]
control_rate_hz: 10
camera:
  name: leftview              # high on the robot's left
  width: 128
  height: 128
proprio_dim: 8
