# The 5-DoF arm (WidowX-like) driven by joint-position deltas; held out of pretraining for the
# data-efficiency study.
name: arm5
kind: arm
pretraining: false
actions_recorded: true
joints: 5
action_space:
  type: joint_delta           # one delta per joint, gripper
  # Each command is clipped to [low, high]; command x scale is its motion per step, in unit.
  dimensions:
    - {name: j1, unit: rad, low: -1, high: 1, scale: 0.1}
    - {name: j2, unit: rad, low: -1, high: 1, scale: 0.1}
    - {name: j3, unit: rad, low: -1, high: 1, scale: 0.1}
    - {name: j4, unit: rad, low: -1, high: 1, scale: 0.1}
    - {name: j5, unit: rad, low: -1, high: 1, scale: 0.1}
    - {name: gripper, unit: "1", low: -1, high: 1, binary: true}  # -1 open, +1 closed
  chunk_size: 8               # 0.64 s at 12.5 Hz
control_rate_hz: 12.5
camera:
  name: rightview             # front right
  width: 128
  height: 128
proprio_dim: 8
proprio_axis_angle_at: 3      # the gripper axis-angle: decoders read it as a rotation matrix
