#!/usr/bin/env bash
# Data efficiency on a robot the policy never saw (UniVLA Fig. 9): its decoder on the frozen
# shipped policy, and direct BC on the same frozen backbone, each trained on 10%, 20%, 50% and
# 100% of the robot's demos, then evaluated on the suite's evaluation states. Every stage
# resumes; a finished one is skipped (its marker and wall seconds are in $WORK/done).
#
#   scripts/data_efficiency.sh                     # arm5 on Spatial, from models/default
#   EMBODIMENT=arm6 SUITE=goal WORK=runs/de_arm6 scripts/data_efficiency.sh
#
# At the end it prints the table (success per fraction, both models) from the evaluations' logs.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${ANYACT:-build/bin/anyact}
EMBODIMENT=${EMBODIMENT:-arm5}
SUITE=${SUITE:-spatial}
MODELS=${MODELS:-models/default}
WORK=${WORK:-runs/data_efficiency_$EMBODIMENT}
DEMOS=${DEMOS:-50}
TRIALS=${TRIALS:-10}
FRACTIONS=${FRACTIONS:-0.1 1.0 0.5 0.2}
DECODER="--steps ${DECODER_STEPS:-20000} --warmup 300 --lr 1e-3 --log-every 500"
BC="--steps ${BC_STEPS:-7500} --warmup 300 --lr 1e-3 --log-every 500"
EVAL="--embodiment $EMBODIMENT --suite $SUITE --trials $TRIALS --temperature 0 --workers 2 --per-task"
DATA="$WORK/data/${EMBODIMENT}_$SUITE.h5"
mkdir -p "$WORK/data" "$WORK/done" "$WORK/eval"

source scripts/lib/stages.sh

# A folder per fraction that shares the frozen policy: the shipped files, this robot's decoder.
policy_copy() {
  rm -rf "$1"
  mkdir -p "$1"
  cp "$MODELS"/{backbone.pt,policy.pt,policy.yaml,manifest.yaml,words.txt} "$1/"
  mkdir -p "$1/decoders"
}
evaluate() {
  local models=$1 log=$2
  "$B" eval offline --models "$models" $EVAL > "$log.part"
  mv "$log.part" "$log"
}

stage data "$B" datagen arm --embodiment "$EMBODIMENT" --suite "$SUITE" --demos "$DEMOS" --seed 1 \
  --out "$DATA"
stage features "$B" features --backbone "$MODELS/backbone.pt" --data "$DATA"
stage label "$B" label --lam "$MODELS/lam" --data "$DATA"
for f in $FRACTIONS; do
  dec="$WORK/decoder_$f"
  bc="$WORK/bc_$f"
  [ -e "$WORK/done/decoder_$f" ] || [ -e "$dec/decoders" ] || policy_copy "$dec"
  stage "decoder_$f" "$B" train decoder --models "$dec" --embodiment "$EMBODIMENT" --data "$DATA" \
    --fraction "$f" $DECODER --threads 2 --resume
  stage "eval_decoder_$f" evaluate "$dec" "$WORK/eval/decoder_$f.txt"
  stage "bc_$f" "$B" train bc --embodiment "$EMBODIMENT" --backbone "$MODELS/backbone.pt" \
    --data "$DATA" --out "$bc" --fraction "$f" $BC --threads 2 --resume
  stage "eval_bc_$f" evaluate "$bc" "$WORK/eval/bc_$f.txt"
done

echo "== wall time per stage:"
for f in "$WORK"/done/*; do echo "$(basename "$f"): $(cat "$f")"; done
echo "== success on $EMBODIMENT $SUITE, $TRIALS trials per task:"
for log in "$WORK"/eval/*.txt; do
  echo "$(basename "$log" .txt): $(grep -E "^\| $EMBODIMENT \| $SUITE \| [0-9]+ \|" "$log" | tail -1)"
done
