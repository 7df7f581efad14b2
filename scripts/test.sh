#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default test labels (unit and integration).
# Pass a CTest label regex to choose others: scripts/test.sh 'unit|integration|sim|slow'.
set -euo pipefail
cd "$(dirname "$0")/.."
labels="${1:-unit|integration}"
scripts/setup.sh
scripts/build.sh
# Integration tests run real processes on domains 100..199, kept apart from a user's domain 0.
export ANYACT_TEST_DOMAIN_BASE="${ANYACT_TEST_DOMAIN_BASE:-100}"
ctest --test-dir build -L "$labels" --output-on-failure -j 2 --timeout 300
