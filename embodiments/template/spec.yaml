# A robot's one home. As copied from embodiments/template (`anyact new robot NAME`) it describes
# the template's toy: a dot on a plain canvas, driven by a velocity (vx, vy) to the corner marker
# of the colour its instruction names. Describe your robot instead; README.md lists the steps.
name: template
kind: other                  # other: tasks x initial states; arm / navigation reuse those episodes
action_space:
  type: continuous
  # One entry per action dimension: the decoder's outputs are mapped into [low, high].
  dimensions:
    - {name: vx, unit: m/s, low: -0.3, high: 0.3}
    - {name: vy, unit: m/s, low: -0.3, high: 0.3}
  chunk_size: 8              # actions per decoded reply: about 0.8 s at the control rate
control_rate_hz: 10
max_steps: 100               # an episode ends after this many steps
camera:
  name: top
  width: 128
  height: 128
proprio_dim: 2               # the dot's position, metres from the canvas centre
