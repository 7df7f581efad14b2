#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default test labels (unit and integration).
# Pass a CTest label regex to choose others: scripts/test.sh 'unit|integration|sim|slow'.
set -euo pipefail
cd "$(dirname "$0")/.."
labels="${1:-unit|integration}"
scripts/setup.sh
scripts/build.sh
# Integration tests run real processes on the 99 domains from a base: 100..198, or 1..99 while
# another run on this host holds the first window (a lock per window, held until this exits).
if [[ -z "${ANYACT_TEST_DOMAIN_BASE:-}" ]]; then
  locks=/tmp/anyact-test-domains
  mkdir -p "$locks"
  for base in 100 1; do
    exec 9>"$locks/base-$base.lock"
    if flock -n 9; then
      export ANYACT_TEST_DOMAIN_BASE=$base
      break
    fi
    exec 9>&-
  done
  if [[ -z "${ANYACT_TEST_DOMAIN_BASE:-}" ]]; then
    echo "test.sh: two other test runs hold domains 1..198; waiting for the first to end"
    exec 9>"$locks/base-100.lock"
    flock 9
    export ANYACT_TEST_DOMAIN_BASE=100
  fi
fi
echo "test.sh: DDS domains from $ANYACT_TEST_DOMAIN_BASE"
out=$(mktemp)
# Inputs several test processes share (demos, seeded models), built once for this run only.
export ANYACT_TEST_SHARED_DIR=$(mktemp -d "${TMPDIR:-/tmp}/anyact-test-run-XXXXXX")
trap 'rm -f "$out"; rm -rf "$ANYACT_TEST_SHARED_DIR"' EXIT
rc=0
ctest --test-dir build -L "$labels" --output-on-failure -j 2 --timeout 300 | tee "$out" || rc=$?
# A skipped test proved nothing: say so where nobody can miss it.
skipped=$(grep -c "(Skipped)" "$out" || true)
if [[ "$skipped" -gt 0 ]]; then
  echo
  echo "test.sh: WARNING: $skipped tests were SKIPPED and did not pass (network namespaces need"
  echo "test.sh: root); their promises are unchecked in this run:"
  grep "(Skipped)" "$out" | sed 's/^/test.sh:   /'
fi
exit "$rc"
