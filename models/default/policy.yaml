# written by anyact; how this model was made and what it measured
kind: policy
command: /tmp/bin/anyact3 train policy --lam /tmp/train/lam_s2 --data /tmp/data/arm7_spatial.h5 --out /tmp/train/models --steps 3000 --threads 1 --resume
git_revision: ae3cdbe3cc6b
seed: 1
steps: 3000
wall_s: 1417.9160302069999
data:
  - /tmp/data/arm7_spatial.h5
settings:
  steps: 3000
  batch: 64
  lr: 0.0003
  warmup: 200
  weight_decay: 0.01
  lr_schedule: cosine to lr/10
  dim: 64
  layers: 2
  heads: 4
  ff_dim: 128
  history_share: 0.500000
  lam: /tmp/train/lam_s2
  backbone_id: 025aba1f2b3e7c4b
metrics:
  val_loss: 0.59111201715590433
  val_token_accuracy: 0.82408414943779473
  val_step_accuracy: 0.44142183532825535
