#!/usr/bin/env bash
# A new user's first command: installs what is missing, builds, and runs the main job.
# Until the policy server and robot clients land, the main job is the transport benchmark:
# real processes exchanging samples over both DDS vendors on this host.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
exec build/bin/anyact bench transport "$@"
