#!/usr/bin/env bash
# The main job: a complete autonomous scanning mission on a built-in simulated building.
# Starts PostgreSQL and every service on loopback, runs one simulated robot through a whole mission with progress
# on the terminal, then writes runs/<mission-id>/{summary.json,combined.ply,planes.json,planes.obj,scans.csv,...} and
# prints the summary.
# The dashboard is live meanwhile: open the printed http://127.0.0.1:PORT/#token=... URL (a free port unless
# --http-port N; --stay keeps everything up after the mission, until Ctrl-C).
# With --thermal (make demo THERMAL=1) the robot takes MoPATD's thermal shots with every scan: a calibration mission
# first (vantage-ctl calibrate: one scan of the calibration targets placed in the world at the start) when the robot
# has no calibration, then the mission, whose results add thermal.ply, anomalies.json, doors.json and orthoimages/.
# With --replay DIR (make demo REPLAY=DIR) the robot replays the recorded scans of DIR instead, as one mission in file
# order (or in the order of --poses FILE, a CSV of priors outside DIR); every file is read once before the stack
# starts, and a bad one (unreadable, cut short, no finite point, a prior without its scan) is named and nothing runs.
# The results are runs/<mission-id>/{summary.json,combined.ply,scans.csv}: scans.csv names each scan by its file,
# with the true pose beside the registered one when --gt FILE gives the recordings' ground truth.
# Usage: scripts/demo.sh [--world NAME|FILE] [--seed N] [--preset 1/32|1/16|1/8] [--registration icp|ndt]
#                       [--realtime] [--thermal] [--tls] [--build DIR] [--replay DIR [--poses FILE] [--gt FILE]]
#   --tls: the mission service reaches registration, nbv and thermal-model over TLS with a throwaway CA (stack.sh).
#   (make demo WORLD=... SEED=...). FILE is a .obj, .ply or .stl mesh, relative to the current folder or the repo root.
set -euo pipefail
caller_dir=$PWD
cd "$(dirname "$0")/.."

world=two_rooms
seed=1
build=build
http_port=
stay=false
registration=icp
thermal=false
replay=
replay_poses=
replay_truth=
agent_options=()
usage="use --world NAME|FILE --seed N --preset 1/32|1/16|1/8 --registration icp|ndt --realtime --thermal --tls --build DIR --http-port N --stay --replay DIR --poses FILE --gt FILE"
while [ $# -gt 0 ]; do
  case "$1" in
    --world) world=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --preset) agent_options+=(--preset "$2"); shift 2 ;;
    --realtime) agent_options+=(--realtime true); shift ;;
    --registration) registration=$2; shift 2 ;;
    --thermal) thermal=true; shift ;;
    --tls) export VANTAGE_STACK_TLS=true; shift ;;
    --build) build=$2; shift 2 ;;
    --http-port) http_port=$2; shift 2 ;;
    --stay) stay=true; shift ;;
    --replay) replay=$2; shift 2 ;;
    --poses) replay_poses=$2; shift 2 ;;
    --gt) replay_truth=$2; shift 2 ;;
    *) echo "demo: unknown option $1 ($usage)" >&2; exit 2 ;;
  esac
done
# The simulated robot's thermal camera (its shots go up with every scan); MoPATD's calibration targets are in view of
# its start for the calibration mission only (below).
# Without --thermal the robot takes no shots: the default demo is the scanning mission it always was.
if [ "$thermal" = true ]; then
  agent_options+=(--thermal true)
else
  agent_options+=(--thermal false)
fi
# A mesh file is passed on as an absolute path: the services run from the repo root, the caller may not.
case "$world" in
  *.obj | *.OBJ | *.ply | *.PLY | *.stl | *.STL)
    if [[ "$world" = /* ]]; then file=$world
    elif [ -f "$caller_dir/$world" ]; then file=$caller_dir/$world
    else file=$PWD/$world; fi
    if [ ! -f "$file" ]; then
      echo "demo: world file '$world' not found (looked relative to $caller_dir and the repo root)" >&2
      exit 2
    fi
    world=$(realpath "$file") ;;
esac
world_label=$(basename "$world")
robot_name="sim-$seed"
export VANTAGE_BIN="$PWD/$build/bin"

# from_caller PATH: PATH as given, made absolute against the caller's folder (the services run from the repo root).
from_caller() {
  if [[ "$1" = /* ]]; then echo "$1"; else echo "$caller_dir/$1"; fi
}
replay_scans=0
if [ -n "$replay" ]; then
  [ "$thermal" = false ] || { echo "demo: --thermal needs the simulated robot, not --replay" >&2; exit 2; }
  replay=$(from_caller "$replay")
  [ -d "$replay" ] || { echo "demo: replay folder '$replay' not found" >&2; exit 2; }
  replay_options=(--driver replay --replay-dir "$replay")
  if [ -n "$replay_poses" ]; then
    replay_poses=$(from_caller "$replay_poses")
    replay_options+=(--replay-poses "$replay_poses")
  fi
  if [ -n "$replay_truth" ]; then
    replay_truth=$(from_caller "$replay_truth")
    [ -f "$replay_truth" ] || { echo "demo: ground-truth file '$replay_truth' not found" >&2; exit 2; }
  fi
  # Every recording read once now: a bad file is named before anything starts, and nothing is left behind.
  check_spool=$(mktemp -d)
  if ! check=$("$VANTAGE_BIN/vantage-agent" "${replay_options[@]}" --replay-check true --spool-dir "$check_spool" 2>&1)
  then
    rm -rf "$check_spool"
    echo "demo: $check" | grep -v "^\[" >&2
    exit 2
  fi
  rm -rf "$check_spool"
  echo "demo: $check"
  replay_scans=$(echo "$check" | sed -n 's/^replay check: \([0-9]*\) scans.*/\1/p')
  agent_options=("${replay_options[@]}")
  world_label="replay-$(basename "$replay")"
  robot_name="replay-1"
fi
RUN_DIR="$PWD/runs/demo-$(date +%Y%m%d-%H%M%S)-seed$seed"
export RUN_DIR
source scripts/stack.sh

# The dashboard: the mission service serves it; the page is opened with the operator token stack_start makes (the
# service keeps only tokens' digests). A free port by default: several demos and tests may run on one machine at once.
[ -n "$http_port" ] || http_port=$(stack_free_port)
export VANTAGE_HTTP_LISTEN="127.0.0.1:$http_port" VANTAGE_WEB_DIR="$PWD/web/dist"
[ -f web/dist/index.html ] || echo "demo: the dashboard is not built (make web); the REST API still answers"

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
stack_start || { echo "demo: the stack did not start (logs in $RUN_DIR/logs)" >&2; exit 1; }
# The robot's token, made with the bootstrap admin token; the agent reads it from its file (stack.sh).
stack_robot_token "$robot_name" || { echo "demo: no robot token made" >&2; exit 1; }
dashboard_url="http://127.0.0.1:$http_port/#token=$(cat "$VANTAGE_TOKEN_FILE")"
echo "demo: tokens (admin, operator, robot) in $RUN_DIR/secrets (mode 0600; vantage-ctl token list|revoke)"
echo "demo: mission service on 127.0.0.1:$MISSION_PORT"
echo "demo: dashboard (live): $dashboard_url"

# start_agent [OPTION...]: the simulated robot with the demo's options and these, back once it has registered.
start_agent() {
  local registered_before
  registered_before=$(grep -c "event=robot_registered\|^robot " "$RUN_DIR/logs/agent.log" 2>/dev/null || true)
  stack_service agent --gateway "127.0.0.1:$MISSION_PORT" --world "$world" --seed "$seed" \
    --spool-dir "$RUN_DIR/spool" --robot-name "$robot_name" --step-times "$RUN_DIR/step_times.csv" \
    ${agent_options[@]+"${agent_options[@]}"} "$@"
  # A world or option the agent cannot use ends it at once (exit 2, the reason in its log): say so instead of waiting.
  agent_pid=$(cat "$RUN_DIR/pids/agent")
  for _ in $(seq 1 600); do
    [ "$(grep -c "event=robot_registered\|^robot " "$RUN_DIR/logs/agent.log" 2>/dev/null || true)" -gt \
      "${registered_before:-0}" ] && break
    if ! kill -0 "$agent_pid" 2>/dev/null; then
      echo "demo: the agent exited at start:" >&2
      tail -5 "$RUN_DIR/logs/agent.log" >&2
      exit 2
    fi
    sleep 0.1
  done
}

if [ "$thermal" = true ]; then
  # The operator sets the calibration targets up for the calibration mission and takes them away before the survey:
  # one agent with the targets in its world serves the calibration mission only, then one without them the survey
  # (left in, the cold discs would be surveyed as cold anomalies on the walls).
  start_agent --calibration-targets true --missions 1
  if "$VANTAGE_BIN/vantage-ctl" calibration --fleet "127.0.0.1:$MISSION_PORT" --robot-name "sim-$seed" \
    --timeout-s 60 >/dev/null 2>&1; then
    echo "demo: robot sim-$seed is calibrated already"
    kill "$agent_pid" 2>/dev/null
  else
    echo "demo: calibrating the thermal camera of robot sim-$seed (a calibration mission: one scan of the targets)"
    calibration=$("$VANTAGE_BIN/vantage-ctl" calibrate --fleet "127.0.0.1:$MISSION_PORT" --robot-name "sim-$seed" \
      --timeout-s 600) || { echo "demo: the calibration failed" >&2; exit 1; }
    echo "demo: calibration: $calibration"
  fi
  # The calibration agent ends once it has heard its mission is done (--missions 1).
  for _ in $(seq 1 600); do kill -0 "$agent_pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$agent_pid" 2>/dev/null; then
    echo "demo: the calibration agent did not end after its mission" >&2
    exit 1
  fi
  echo "demo: calibration targets taken away; the robot surveys without them"
  start_agent
else
  start_agent
fi
mission_options=()
# A replay is one scan per recording: the mission ends after the last.
[ -z "$replay" ] || mission_options+=(--max-scans "$replay_scans")
mission_id=$("$VANTAGE_BIN/vantage-ctl" create-mission --fleet "127.0.0.1:$MISSION_PORT" --robot-name "$robot_name" \
  --name "demo-$world_label-seed$seed" --registration "$registration" --timeout-s 60 \
  ${mission_options[@]+"${mission_options[@]}"})
if [ -n "$replay" ]; then
  echo "demo: mission $mission_id replays $replay_scans scans of $replay; following its events"
else
  echo "demo: mission $mission_id started on world '$world_label' (seed $seed); following its events"
fi

# In the background with `wait`, so an INT or TERM sent to this script alone (not only a terminal's Ctrl-C to the
# whole group) runs the trap at once instead of after the watch ends.
status=0
"$VANTAGE_BIN/vantage-ctl" watch --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission_id" --timeout-s 3600 &
watch_pid=$!
wait "$watch_pid" || status=$?
watch_pid=""

out="$PWD/runs/$mission_id"
mkdir -p "$out"
step_times=()
if [ -s "$RUN_DIR/step_times.csv" ]; then
  cp "$RUN_DIR/step_times.csv" "$out/step_times.csv"
  step_times=(--step-times "$out/step_times.csv")
fi
if [ -n "$replay" ]; then
  replay_results=(--replay-dir "$replay")
  [ -z "$replay_poses" ] || replay_results+=(--replay-poses "$replay_poses")
  [ -z "$replay_truth" ] || replay_results+=(--ground-truth "$replay_truth")
  "$VANTAGE_BIN/vantage-eval" --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission_id" --out "$out" \
    "${replay_results[@]}" || status=1
  mv "$RUN_DIR/logs" "$out/logs" 2>/dev/null || true
  echo "demo: results in $out (summary.json, combined.ply, scans.csv, logs/)"
  exit $status
fi
"$VANTAGE_BIN/vantage-eval" --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission_id" --world "$world" --seed "$seed" \
  --out "$out" ${step_times[@]+"${step_times[@]}"}
mv "$RUN_DIR/logs" "$out/logs" 2>/dev/null || true
echo "demo: results in $out (summary.json, combined.ply, planes.json, planes.obj, planes_score.json," \
  "scans.csv, step_times.csv, logs/$([ "$thermal" = true ] && echo ", thermal.ply, anomalies.json, doors.json, orthoimages/"))"
if [ "$stay" = true ]; then
  echo "demo: the stack and the dashboard stay up until Ctrl-C: $dashboard_url"
  while kill -0 "$(cat "$RUN_DIR/pids/mission")" 2>/dev/null; do sleep 1; done
fi
exit $status
