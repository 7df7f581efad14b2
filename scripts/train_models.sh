#!/usr/bin/env bash
# Trains a models folder from data this project generates with fixed seeds, stage by stage:
# demos -> LAM (stage 1 with backbone pretraining, stage 2) -> feature cache -> labels ->
# generalist policy -> each robot's decoder on the frozen policy, plus the direct-BC baseline.
# Every stage resumes: rerun the script after a stop and it continues where it was; a stage that
# finished is skipped (its marker and wall seconds are in $WORK/done).
#
#   scripts/train_models.sh            # what models/default and models/bc_arm7 were made with
#   WORK=runs/mine OUT=models/mine scripts/train_models.sh
#
# The LAM and the policy learn from arm7's Spatial demos (PRETRAIN); the arm6 (Goal), navigation
# and diff_drive decoders are then trained on that frozen policy from their own demos. The LAM is
# copied into the folder (lam/), so a new robot's demos can be labelled from it.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${ANYACT:-build/bin/anyact}
WORK=${WORK:-runs/train}
OUT=${OUT:-$WORK/models}
BC_OUT=${BC_OUT:-$WORK/bc_arm7}
LAM="--model-dim 64 --blocks 2 --heads 4 --batch 32"
POLICY_STEPS=${POLICY_STEPS:-3000}
# The navigating robots' decoders: 20000 steps (3000 before; docs/policy.md has both).
NAV_DECODER="--steps ${NAV_DECODER_STEPS:-20000} --warmup 300 --lr 1e-3"
# The arms' decoders: 30000 steps instead of 3000 took arm7 from 30% to 74% on Spatial and arm6
# from 12% to 41% on Goal (docs/policy.md).
ARM_DECODER="--steps ${ARM_DECODER_STEPS:-30000} --warmup 300 --lr 1e-3"
# BC on the frozen backbone, as long as the decoders train: 79% on Spatial (28% at 1500 steps;
# 63% with its backbone trained end to end for 4000 steps, --train-backbone).
BC="--steps ${BC_STEPS:-15000} --warmup 300 --lr 1e-3"
mkdir -p "$WORK/data" "$WORK/done"

source scripts/lib/stages.sh

ARM7="$WORK/data/arm7_spatial.h5"
ARM6="$WORK/data/arm6_goal.h5"
NAV="$WORK/data/nav_train.h5"
DD="$WORK/data/diff_drive_train.h5"
stage data_arm7 "$B" datagen arm --embodiment arm7 --suite spatial --demos 50 --seed 1 --out "$ARM7"
stage data_arm6 "$B" datagen arm --embodiment arm6 --suite goal --demos 20 --seed 1 --out "$ARM6"
stage nav_episodes "$B" datagen nav-episodes --out "$WORK/data/r2r" --scale 0.05
stage data_nav "$B" datagen nav --episodes "$WORK/data/r2r" --split train --out "$NAV"
# --force: a stop mid-stage leaves a partial file; the expert regenerates the same demos.
stage data_diff_drive "$B" datagen robot --embodiment diff_drive --demos 200 --nav-scale 0.05 \
  --out "$DD" --force

stage lam_stage1 "$B" train lam --stage 1 --out "$WORK/lam_s1" --data "$ARM7" $LAM \
  --steps 2000 --backbone-steps 1000 --resume
stage lam_stage2 "$B" train lam --stage 2 --init "$WORK/lam_s1" --out "$WORK/lam_s2" \
  --data "$ARM7" $LAM --steps 1000 --resume
# The cache first: labelling then reads it instead of re-running the backbone.
stage features "$B" features --backbone "$WORK/lam_s2/backbone.pt" --data "$ARM7" "$ARM6" "$NAV" \
  "$DD"
stage label "$B" label --lam "$WORK/lam_s2" --data "$ARM7" "$ARM6" "$NAV" "$DD"
stage policy "$B" train policy --lam "$WORK/lam_s2" --data "$ARM7" --out "$OUT" \
  --steps "$POLICY_STEPS" --threads 1 --resume
stage decoder_arm7 "$B" train decoder --models "$OUT" --embodiment arm7 --data "$ARM7" \
  $ARM_DECODER --threads 2 --resume
stage decoder_arm6 "$B" train decoder --models "$OUT" --embodiment arm6 --data "$ARM6" \
  $ARM_DECODER --threads 2 --resume
stage decoder_nav "$B" train decoder --models "$OUT" --embodiment planar_nav --data "$NAV" \
  $NAV_DECODER --threads 1 --resume
stage decoder_diff_drive "$B" train decoder --models "$OUT" --embodiment diff_drive --data "$DD" \
  $NAV_DECODER --threads 1 --resume
ship_lam() {
  mkdir -p "$OUT/lam"
  cp "$WORK"/lam_s2/{lam.pt,backbone.pt,vocab.txt,train_config.yaml} "$OUT/lam/"
}
stage lam_in_models ship_lam
stage bc_arm7 "$B" train bc --embodiment arm7 --backbone "$WORK/lam_s2/backbone.pt" \
  --data "$ARM7" --out "$BC_OUT" $BC --threads 2 --resume
echo "== wall time per stage:"
for f in "$WORK"/done/*; do echo "$(basename "$f"): $(cat "$f")"; done
