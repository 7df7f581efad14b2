# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact train decoder --models runs/session21/long_arm6 --embodiment arm6 --data runs/session19/arm6_goal.h5 --steps 30000 --warmup 300 --lr 1e-3 --threads 1 --loss l2 --log-every 500
git_revision: 6ba9a11233dc
seed: 1
steps: 30000
wall_s: 337.83941707999998
data:
  - /work/main/runs/session19/arm6_goal.h5
settings:
  steps: 30000
  batch: 64
  lr: 0.001
  warmup: 300
  weight_decay: 0.01
  lr_schedule: cosine to lr/10
  embodiment: arm6
  fraction: 1.000000
  demos: 188
  chunk_size: 6
  proprio_dim: 8
  spatial_readout: yes
  loss: l2
  backbone: frozen
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_l1: 0.085862790300546443
  val_l1_first_step: 0.081744309722400099
