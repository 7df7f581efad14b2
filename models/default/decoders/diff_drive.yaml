# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact train decoder --models runs/session21/long_diff_drive --embodiment diff_drive --data runs/session20/dd_train.h5 --steps 20000 --warmup 300 --lr 1e-3 --threads 1 --log-every 500
git_revision: a8e2c06a444e-dirty
seed: 1
steps: 20000
wall_s: 260.81400821300002
data:
  - /work/main/runs/session20/dd_train.h5
settings:
  steps: 20000
  batch: 64
  lr: 0.001
  warmup: 300
  weight_decay: 0.01
  lr_schedule: cosine to lr/10
  embodiment: diff_drive
  fraction: 1.000000
  demos: 200
  chunk_size: 4
  proprio_dim: 0
  spatial_readout: yes
  loss: l2
  backbone: frozen
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_l1: 0.053224893472847153
  val_l1_first_step: 0.062665055543377549
