# A differential-drive base in the navigation houses: continuous (linear, angular) velocities at
# 5 Hz instead of VLN-CE's STOP/FORWARD/TURN, a low, narrower camera, and a stop command. Held
# out of the generalist's pretraining: its decoder learns on the frozen shipped policy.
name: diff_drive
kind: navigation             # runs the navigation splits, scored by VLN-CE's metrics
pretraining: false
action_space:
  type: velocity
  dimensions:
    - {name: linear, unit: m/s, low: 0, high: 0.6}       # forward only
    - {name: angular, unit: rad/s, low: -1.5, high: 1.5}  # counter-clockwise
    - {name: stop, unit: "1", low: 0, high: 1, binary: true}  # 1 ends the episode where it is
  chunk_size: 4              # 0.8 s at the control rate
control_rate_hz: 5
max_steps: 400
agent:
  radius_m: 0.1
  eye_height_m: 0.6
camera:
  name: front
  width: 128
  height: 128
  hfov_deg: 70
proprio_dim: 0
success_distance_m: 3.0
