# The smaller 6-DoF arm (UR-like): delta position and yaw, pointing down, at 10 Hz.
name: arm6
kind: arm
pretraining: true
actions_recorded: true
joints: 6
action_space:
  type: delta_position_yaw    # dpos(3), dyaw, gripper
  # Each command is clipped to [low, high]; command x scale is its motion per step, in unit.
  dimensions:
    - {name: dx, unit: m, low: -1, high: 1, scale: 0.06}
    - {name: dy, unit: m, low: -1, high: 1, scale: 0.06}
    - {name: dz, unit: m, low: -1, high: 1, scale: 0.06}
    - {name: dyaw, unit: rad, low: -1, high: 1, scale: 0.4}
    - {name: gripper, unit: "1", low: -1, high: 1, binary: true}  # -1 open, +1 closed
  chunk_size: 6               # 0.6 s at 10 Hz
control_rate_hz: 10
camera:
  name: leftview              # high on the robot's left
  width: 128
  height: 128
proprio_dim: 8
proprio_axis_angle_at: 3      # the gripper axis-angle: decoders read it as a rotation matrix
