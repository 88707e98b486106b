#!/usr/bin/env bash
# The main job: a complete autonomous scanning mission on a built-in simulated building.
# Starts PostgreSQL and every service on loopback, runs one simulated robot through a whole mission with progress
# on the terminal, then writes runs/<mission-id>/{summary.json,combined.ply,scans.csv} and prints the summary.
# Usage: scripts/demo.sh [--world NAME] [--seed N] [--build DIR]       (make demo WORLD=... SEED=...)
set -euo pipefail
cd "$(dirname "$0")/.."

world=two_rooms
seed=1
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --world) world=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    *) echo "demo: unknown option $1 (use --world NAME --seed N --build DIR)" >&2; exit 2 ;;
  esac
done

export VANTAGE_BIN="$PWD/$build/bin"
RUN_DIR="$PWD/runs/demo-$(date +%Y%m%d-%H%M%S)-seed$seed"
export RUN_DIR
source scripts/stack.sh

out=""
watch_pid=""
cleanup() {
  trap - INT TERM EXIT
  [ -n "$watch_pid" ] && kill "$watch_pid" 2>/dev/null
  echo "demo: stopping the stack"
  stack_stop
  # The run folder (database, spool, pids) is scratch once the results are written; kept when they are not.
  if [ -n "$out" ] && [ -f "$out/summary.json" ]; then rm -rf "$RUN_DIR"; fi
}
trap cleanup EXIT
trap 'echo; echo "demo: interrupted"; exit 130' INT TERM

echo "demo: starting PostgreSQL and the services (logs in $RUN_DIR/logs)"
stack_start
echo "demo: mission service on 127.0.0.1:$MISSION_PORT"

stack_service agent --gateway "127.0.0.1:$MISSION_PORT" --world "$world" --seed "$seed" \
  --spool-dir "$RUN_DIR/spool" --robot-name "sim-$seed"
mission_id=$("$VANTAGE_BIN/vantage-ctl" create-mission --fleet "127.0.0.1:$MISSION_PORT" --robot-name "sim-$seed" \
  --name "demo-$world-seed$seed" --timeout-s 60)
echo "demo: mission $mission_id started on world '$world' (seed $seed); following its events"

# In the background with `wait`, so an INT or TERM sent to this script alone (not only a terminal's Ctrl-C to the
# whole group) runs the trap at once instead of after the watch ends.
status=0
"$VANTAGE_BIN/vantage-ctl" watch --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission_id" --timeout-s 3600 &
watch_pid=$!
wait "$watch_pid" || status=$?
watch_pid=""

out="$PWD/runs/$mission_id"
mkdir -p "$out"
"$VANTAGE_BIN/vantage-eval" --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission_id" --world "$world" --seed "$seed" \
  --out "$out"
mv "$RUN_DIR/logs" "$out/logs" 2>/dev/null || true
echo "demo: results in $out (summary.json, combined.ply, scans.csv, logs/)"
exit $status
