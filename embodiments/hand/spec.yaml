# A free-floating two-finger gripper doing the same tasks: its videos are used without their
# actions, as the paper uses human videos.
name: hand
kind: video_only
pretraining: true
actions_recorded: false       # recorded for probes, never used for policy training
joints: 4                     # three slides and a yaw hinge
action_space:
  type: delta_position_yaw
  # Each command is clipped to [low, high]; command x scale is its motion per step, in unit.
  dimensions:
    - {name: dx, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dy, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dz, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dyaw, unit: rad, low: -1, high: 1, scale: 0.5}
    - {name: gripper, unit: "1", low: -1, high: 1, binary: true}  # -1 open, +1 closed
  chunk_size: 12              # 0.6 s at 20 Hz
control_rate_hz: 20
camera:
  name: handview              # behind and to the right
  width: 128
  height: 128
proprio_dim: 8
proprio_axis_angle_at: 3      # the gripper axis-angle: decoders read it as a rotation matrix
