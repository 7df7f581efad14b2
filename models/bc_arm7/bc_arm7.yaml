# written by anyact; how this model was made and what it measured
kind: bc
command: /tmp/bin/anyact train bc --embodiment arm7 --backbone runs/session18/train/lam_s1/backbone.pt --data runs/session18/data/arm7_spatial.h5 --out runs/session19/bc_e2e_l2 --steps 4000 --warmup 100 --lr 1e-3 --threads 2 --train-backbone --resume
git_revision: a40f696b493e-dirty
seed: 1
steps: 4000
wall_s: 582.810314662
data:
  - /work/main/runs/session18/data/arm7_spatial.h5
settings:
  steps: 4000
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
  backbone: trained here, shift 8
  backbone_id: 467113f554033413
metrics:
  val_l1: 0.093624211515641459
  val_l1_first_step: 0.078898878911411369
