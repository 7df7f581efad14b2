#!/usr/bin/env bash
# A flood of malformed Observations while the demo's four robots run (issue 26's flood bench):
# launch/demo.yaml twice on a fresh domain, once quiet and once with an outside Fast DDS peer
# writing COUNT corrupt samples (a boolean byte of 2) back to back on the Observation topic.
# Prints, per run, each robot's round-trip p99, the server's peak RSS, what the server rejected
# and what the peer sent. Needs a build (scripts/build.sh); not a test: the machine is shared.
#
#   scripts/bench_flood.sh              # 100000 samples on domain 60
#   COUNT=20000 DOMAIN=61 scripts/bench_flood.sh
set -euo pipefail
cd "$(dirname "$0")/.."
B=${ANYACT:-build/bin/anyact}
PEER=${PEER:-build/tests/raw_observation_peer}
COUNT=${COUNT:-100000}
DOMAIN=${DOMAIN:-60}
WORK=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/anyact-flood-XXXXXX")}

# Largest VmRSS (MB) of the server of this domain while the launch runs.
peak_rss() {
  local launch=$1 peak=0 pid rss
  while kill -0 "$launch" 2>/dev/null; do
    pid=$(pgrep -f "serve --models models/default.*--domain $DOMAIN" | head -1 || true)
    if [ -n "$pid" ]; then
      rss=$(awk '/VmRSS/ {print int($2 / 1024)}' "/proc/$pid/status" 2>/dev/null || echo 0)
      [ "${rss:-0}" -gt "$peak" ] && peak=$rss
    fi
    sleep 0.5
  done
  echo "$peak"
}

echo "| run | arm7 p99 ms | arm6 p99 ms | planar_nav p99 ms | diff_drive p99 ms | server peak RSS MB | rejected by the server | sent by the peer |"
echo "|---|---|---|---|---|---|---|---|"
for run in quiet flood; do
  out="$WORK/$run"
  mkdir -p "$out"
  "$B" launch launch/demo.yaml --domain "$DOMAIN" --logs "$out/logs" > "$out/launch.txt" 2>&1 &
  launch=$!
  sent="-"
  if [ "$run" = flood ]; then
    "$PEER" bool2 "$DOMAIN" "$COUNT" flood > "$out/peer.txt" 2>&1 &
    peer=$!
  fi
  rss=$(peak_rss "$launch")
  wait "$launch" || echo "launch exited with $? (see $out/launch.txt)" >&2
  if [ "$run" = flood ]; then
    kill "$peer" 2>/dev/null || true  # it waits for acknowledgments a stopped server never gives
    wait "$peer" 2>/dev/null || true
    # "sent N" when it finished; else the last "written N" (a multiple of 500) before the stop.
    sent=$(grep -o "sent [0-9]*" "$out/peer.txt" | grep -o "[0-9]*" ||
      grep -o "written [0-9]*" "$out/peer.txt" | tail -1 | grep -o "[0-9]*" | sed 's/$/ or more/' ||
      echo "?")
  fi
  p99() { grep "^| $1 |" "$out/launch.txt" | grep -o "rtt_p99_ms [0-9.]*" | awk '{print $2}'; }
  rejected=$(grep -o "[0-9]* rejected by the transport" "$out/logs/server.log" | grep -o "^[0-9]*" | tail -1)
  echo "| $run | $(p99 arm7) | $(p99 arm6) | $(p99 planar_nav) | $(p99 diff_drive) | $rss | ${rejected:-?} | $sent |"
done
echo "(logs in $WORK)"
