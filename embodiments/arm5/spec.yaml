# The 5-DoF arm (WidowX-like) driven by joint-position deltas; held out of pretraining for the
# data-efficiency study.
name: arm5
kind: arm
pretraining: false
actions_recorded: true
joints: 5
action_space:
  type: joint_delta           # one delta per joint, gripper
  dim: 6
  joint_scale_rad: 0.1
  gripper: [-1 open, +1 closed]
control_rate_hz: 12.5
camera:
  name: rightview             # front right
  width: 128
  height: 128
proprio_dim: 8
