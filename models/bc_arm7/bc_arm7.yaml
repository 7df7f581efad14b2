# written by anyact; how this model was made and what it measured
kind: bc
command: /tmp/bin/anyact8 train bc --embodiment arm7 --backbone runs/session18/train/lam_s1/backbone.pt --data runs/session18/data/arm7_spatial.h5 --out runs/session19/bc_k --steps 1500 --warmup 100 --lr 1e-3 --threads 2
git_revision: 3f57ad666597-dirty
seed: 1
steps: 1500
wall_s: 1515.3433100909999
data:
  - /work/main/runs/session18/data/arm7_spatial.h5
settings:
  steps: 1500
  batch: 64
  lr: 0.001
  warmup: 100
  weight_decay: 0.01
  lr_schedule: cosine to lr/10
  embodiment: arm7
  fraction: 1.000000
  demos: 475
  chunk_size: 12
  proprio_dim: 8
  spatial_readout: yes
  loss: l2
  backbone: frozen
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_l1: 0.10795845558707705
  val_l1_first_step: 0.09100533767131716
