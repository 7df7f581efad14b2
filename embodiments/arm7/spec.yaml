# The 7-DoF arm of sim_clients/mujoco_arm (Panda-like), with LIBERO's action convention.
name: arm7
kind: arm
pretraining: true
actions_recorded: true
joints: 7
action_space:
  type: delta_pose            # robosuite OSC_POSE: dpos(3), axis-angle(3), gripper
  # Each command is clipped to [low, high]; command x scale is its motion per step, in unit.
  dimensions:
    - {name: dx, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dy, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: dz, unit: m, low: -1, high: 1, scale: 0.05}
    - {name: rx, unit: rad, low: -1, high: 1, scale: 0.5}   # axis-angle
    - {name: ry, unit: rad, low: -1, high: 1, scale: 0.5}
    - {name: rz, unit: rad, low: -1, high: 1, scale: 0.5}
    - {name: gripper, unit: "1", low: -1, high: 1, binary: true}  # -1 open, +1 closed
  chunk_size: 12              # UniVLA's LIBERO chunk: 0.6 s at 20 Hz
control_rate_hz: 20
camera:
  name: agentview             # in front of the table, facing the robot
  width: 128
  height: 128
proprio_dim: 8                # gripper position, axis-angle, two finger slides
proprio_axis_angle_at: 3      # the gripper axis-angle: decoders read it as a rotation matrix
