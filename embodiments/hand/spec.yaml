# A free-floating two-finger gripper doing the same tasks: its videos are used without their
# actions, as the paper uses human videos.
name: hand
kind: video_only
pretraining: true
actions_recorded: false       # recorded for probes, never used for policy training
joints: 4                     # three slides and a yaw hinge
action_space:
  type: delta_position_yaw
  dim: 5
  position_scale_m: 0.05
  rotation_scale_rad: 0.5
  gripper: [-1 open, +1 closed]
control_rate_hz: 20
camera:
  name: handview              # behind and to the right
  width: 128
  height: 128
proprio_dim: 8
