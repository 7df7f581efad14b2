# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact train decoder --models runs/session21/long_planar_nav --embodiment planar_nav --data runs/session19/nav_train.h5 --steps 20000 --warmup 300 --lr 1e-3 --threads 1 --log-every 500
git_revision: a8e2c06a444e-dirty
seed: 1
steps: 20000
wall_s: 255.03404964399999
data:
  - /work/main/runs/session19/nav_train.h5
settings:
  steps: 20000
  batch: 64
  lr: 0.001
  warmup: 300
  weight_decay: 0.01
  lr_schedule: cosine to lr/10
  embodiment: planar_nav
  fraction: 1.000000
  demos: 540
  chunk_size: 4
  proprio_dim: 0
  spatial_readout: yes
  backbone: frozen
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_cross_entropy: 0.23295681676518484
  val_accuracy: 0.90347309136420528
