# written by anyact; how this model was made and what it measured
kind: decoder
command: /tmp/bin/anyact_s20 train decoder --models dd_f1.0 --embodiment diff_drive --data dd_train.h5 --fraction 1.0 --steps 3000 --warmup 100 --lr 1e-3 --threads 1
git_revision: 0a7398b5a6ed-dirty
seed: 1
steps: 3000
wall_s: 34.492615129999997
data:
  - /work/main/runs/session20/dd_train.h5
settings:
  steps: 3000
  batch: 64
  lr: 0.001
  warmup: 100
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
  val_l1: 0.11242568106348258
  val_l1_first_step: 0.11825925506042599
