# written by anyact; how this model was made and what it measured
kind: bc
command: /tmp/bin/anyact train bc --embodiment arm7 --backbone runs/session18/train/lam_s1/backbone.pt --data runs/session18/data/arm7_spatial.h5 --out runs/session21/bc_long --steps 15000 --warmup 300 --lr 1e-3 --threads 1 --log-every 500 --resume
git_revision: 2e8310127d85-dirty
seed: 1
steps: 15000
wall_s: 1384.703821735
data:
  - /work/main/runs/session18/data/arm7_spatial.h5
settings:
  steps: 15000
  batch: 64
  lr: 0.001
  warmup: 300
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
  val_l1: 0.082793497369250568
  val_l1_first_step: 0.060953936939307694
