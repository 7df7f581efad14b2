# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact6 train decoder --models runs/session19/latent_arm6 --embodiment arm6 --data runs/session19/arm6_goal.h5 --steps 2000 --warmup 100 --lr 1e-3 --threads 1 --loss l2
git_revision: 9285ee2b4a17-dirty
seed: 1
steps: 2000
wall_s: 22.918699775
data:
  - /work/main/runs/session19/arm6_goal.h5
settings:
  steps: 2000
  batch: 64
  lr: 0.001
  warmup: 100
  weight_decay: 0.01
  lr_schedule: cosine to lr/10
  embodiment: arm6
  fraction: 1.000000
  demos: 188
  chunk_size: 6
  proprio_dim: 8
  spatial_readout: yes
  backbone: frozen
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_l1: 0.12574882298870815
  val_l1_first_step: 0.12554663986456199
