#!/usr/bin/env bash
# A new user's first command: installs what is missing, builds, and runs the main job: the policy
# server and three robots (two arms, one navigation agent) as separate processes over DDS, with
# the results table at the end and a video per episode under runs/demo/videos.
# Until trained models ship, models/default holds seeded, untrained weights (`anyact models init`):
# the whole system runs, but the robots do not succeed yet.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
if [ ! -f models/default/manifest.yaml ]; then
  build/bin/anyact models init --out models/default --seed 1
fi
exec build/bin/anyact launch launch/demo.yaml --logs runs/demo/logs "$@"
