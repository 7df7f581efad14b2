# Sourced by the resumable pipelines (train_models.sh, data_efficiency.sh): `stage NAME CMD...`
# runs CMD once; its marker and wall seconds go to $WORK/done/NAME, and a rerun skips it.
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
