# The navigation agent of sim_clients/planar_nav: a disc in a Box2D house, VLN-CE's actions.
name: planar_nav
kind: navigation
action_space:
  type: discrete
  actions: [STOP, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT]   # ids 0..3, as habitat's
  forward_step_m: 0.25
  turn_deg: 15
  # The decoder predicts this many future actions per call (UniVLA's R2R head: 4 steps x 4 classes).
  chunk_size: 4
control_rate_hz: 5          # nominal: one action per step; the latent window k = 5 steps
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
success_distance_m: 3.0
