# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact train decoder --models runs/session21/latent_long --embodiment arm7 --data runs/session18/data/arm7_spatial.h5 --steps 30000 --warmup 300 --lr 1e-3 --threads 2 --loss l2 --log-every 500 --force
git_revision: baba5b9ebc6d
seed: 1
steps: 30000
wall_s: 1075.648068517
data:
  - /work/main/runs/session18/data/arm7_spatial.h5
settings:
  steps: 30000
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
  val_l1: 0.083734065709666794
  val_l1_first_step: 0.060484149430204449
