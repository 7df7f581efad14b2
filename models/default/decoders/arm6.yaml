# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact6 train decoder --models runs/session25/arm6/models --embodiment arm6 --data runs/session25/arm6/arm6_goal.h5 --steps 30000 --warmup 300 --lr 1e-3 --threads 2 --loss l2 --log-every 500 --resume
git_revision: 3f060dff3246
seed: 1
steps: 30000
wall_s: 1384.432321667
data:
  - /work/main/runs/session25/arm6/arm6_goal.h5
settings:
  steps: 30000
  batch: 64
  lr: 0.001
  warmup: 300
  weight_decay: 0.01
  lr_schedule: cosine to lr/10
  embodiment: arm6
  fraction: 1.000000
  demos: 194
  chunk_size: 6
  proprio_dim: 8
  spatial_readout: yes
  loss: l2
  backbone: frozen
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_l1: 0.07579284287364034
  val_l1_first_step: 0.070604587736583888
