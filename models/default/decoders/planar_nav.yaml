# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact6 train decoder --models runs/session19/latent_nav --embodiment planar_nav --data runs/session19/nav_train.h5 --steps 2000 --warmup 100 --lr 1e-3 --threads 1
git_revision: 9285ee2b4a17-dirty
seed: 1
steps: 2000
wall_s: 31.589293114
data:
  - /work/main/runs/session19/nav_train.h5
settings:
  steps: 2000
  batch: 64
  lr: 0.001
  warmup: 100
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
  val_cross_entropy: 0.68039052626665897
  val_accuracy: 0.73060075093867338
