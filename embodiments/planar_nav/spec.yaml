# The navigation agent of sim_clients/planar_nav: a disc in a Box2D house, VLN-CE's actions.
name: planar_nav
kind: navigation
action_space:
  type: discrete
  # One dimension, the id of the action taken; its names follow.
  dimensions:
    - {name: action, unit: id, low: 0, high: 3}
  actions: [STOP, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT]   # ids 0..3, as habitat's
  forward_step_m: 0.25
  turn_deg: 15
  # The decoder predicts this many future actions per call (UniVLA's R2R head: 4 steps x 4 classes).
  chunk_size: 4
control_rate_hz: 5          # nominal: one action per step; the LAM pairs frames 1 step apart
max_steps: 500
agent:
  radius_m: 0.1
  eye_height_m: 1.25
camera:
  name: egocentric
  width: 128
  height: 128
  hfov_deg: 90
  depth: false
proprio_dim: 0              # no proprioception: the camera is all it has
success_distance_m: 3.0
