#!/usr/bin/env bash
# A new user's first command: installs what is missing, builds, and runs the main job: the policy
# server and four robots (two arms, the navigation agent, a differential-drive base) as separate
# processes over DDS, with the results table at the end and a video per episode under
# runs/demo/videos.
# The robots run on the shipped models in models/default (scripts/train_models.sh made them;
# docs/policy.md has what they measure).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
exec build/bin/anyact launch launch/demo.yaml --logs runs/demo/logs "$@"
