#!/usr/bin/env bash
# Trains a models folder from data this project generates with fixed seeds, stage by stage:
# demos -> LAM (stage 1 with backbone pretraining, stage 2) -> labels -> feature cache ->
# generalist policy -> each robot's decoder, plus the direct-BC baseline on the same demos.
# Every stage resumes: rerun the script after a stop and it continues where it was; a stage that
# finished is skipped (its marker is in $WORK/done).
#
#   scripts/train_models.sh                      # arm7 on the Spatial suite
#   EMBODIMENTS="arm7 arm6" SUITES="spatial goal" OUT=models/mine scripts/train_models.sh
set -euo pipefail
cd "$(dirname "$0")/.."
B=${ANYACT:-build/bin/anyact}
WORK=${WORK:-runs/train}
OUT=${OUT:-$WORK/models}
EMBODIMENTS=${EMBODIMENTS:-arm7}
SUITES=${SUITES:-spatial}
DEMOS=${DEMOS:-50}
LAM="--model-dim 64 --blocks 2 --heads 4 --batch 32"
POLICY_STEPS=${POLICY_STEPS:-4000}
DECODER_STEPS=${DECODER_STEPS:-3000}
BC_STEPS=${BC_STEPS:-4000}
mkdir -p "$WORK/data" "$WORK/done"

stage() {
  local name=$1
  shift
  if [ -e "$WORK/done/$name" ]; then
    echo "== $name: done earlier"
    return
  fi
  echo "== $name: $*"
  local start=$SECONDS
  "$@"
  echo "$((SECONDS - start)) s" > "$WORK/done/$name"
}

DATA=()
for e in $EMBODIMENTS; do
  for s in $SUITES; do
    f="$WORK/data/${e}_${s}.h5"
    stage "data_${e}_${s}" "$B" datagen arm --embodiment "$e" --suite "$s" --demos "$DEMOS" \
      --seed 1 --out "$f"
    DATA+=("$f")
  done
done

stage lam_stage1 "$B" train lam --stage 1 --out "$WORK/lam_s1" --data "${DATA[@]}" $LAM \
  --steps 2000 --backbone-steps 1000 --resume
stage lam_stage2 "$B" train lam --stage 2 --init "$WORK/lam_s1" --out "$WORK/lam_s2" \
  --data "${DATA[@]}" $LAM --steps 1000 --resume
stage label "$B" label --lam "$WORK/lam_s2" --data "${DATA[@]}"
stage features "$B" features --backbone "$WORK/lam_s2/backbone.pt" --data "${DATA[@]}"
stage policy "$B" train policy --lam "$WORK/lam_s2" --data "${DATA[@]}" --out "$OUT" \
  --steps "$POLICY_STEPS" --resume
for e in $EMBODIMENTS; do
  stage "decoder_$e" "$B" train decoder --models "$OUT" --embodiment "$e" --data "${DATA[@]}" \
    --steps "$DECODER_STEPS" --resume
  stage "bc_$e" "$B" train bc --embodiment "$e" --backbone "$WORK/lam_s2/backbone.pt" \
    --data "${DATA[@]}" --out "$OUT-bc-$e" --steps "$BC_STEPS" --resume
done
echo "== wall time per stage (s):"
for f in "$WORK"/done/*; do echo "$(basename "$f"): $(cat "$f")"; done
