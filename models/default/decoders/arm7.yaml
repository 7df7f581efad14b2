# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact6 train decoder --models runs/session19/latent --embodiment arm7 --data runs/session18/data/arm7_spatial.h5 --steps 3000 --warmup 100 --lr 1e-3 --threads 1 --loss l2
git_revision: 9285ee2b4a17-dirty
seed: 1
steps: 3000
wall_s: 30.869290603
data:
  - /work/main/runs/session18/data/arm7_spatial.h5
settings:
  steps: 3000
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
  backbone: frozen
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_l1: 0.10140858539565684
  val_l1_first_step: 0.086251057085641777
