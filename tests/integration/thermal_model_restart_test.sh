#!/usr/bin/env bash
# The thermal-model service killed mid-mission: two missions of the same simulated world and seed on one stack on
# loopback (a real PostgreSQL), the first left alone, the second with vantage-thermal-model killed (SIGKILL) once its
# planes hold two scans and started again once a plan step has been postponed for want of it.
# Asserts: while the service is down the plan step waits (no plan after the scan registered meanwhile); both missions
# complete; the restarted service is re-sent the scans it lost; the second mission's final planes are built from
# every registered scan and equal the first's: the same count and labels, normals within 0.1 deg, offsets and
# centroids within 1 cm, areas within 2 %.
# Usage: tests/integration/thermal_model_restart_test.sh BIN_DIR [WORLD] [SEED]
set -euo pipefail
cd "$(dirname "$0")/../.."
export VANTAGE_BIN=$(realpath "${1:?usage: thermal_model_restart_test.sh BIN_DIR [WORLD] [SEED]}")
world=${2:-two_rooms}
seed=${3:-3}
RUN_DIR=$(mktemp -d "${TMPDIR:-/tmp}/vantage-it-planes.XXXXXX")
export RUN_DIR
source scripts/stack.sh

fail() {
  echo "FAIL: $*" >&2
  for log in "$RUN_DIR"/logs/*.log; do echo "--- tail of $log" >&2; tail -15 "$log" >&2; done
  exit 1
}
finish() {
  stack_stop
  if [ -n "${KEEP_RUN_DIR:-}" ]; then echo "run folder kept: $RUN_DIR"; else rm -rf "$RUN_DIR"; fi
}
# Bounded in time: the whole test stops itself after 25 minutes (its sleep is killed with it, see mission_test.sh).
( sleep 1500; echo "FAIL: thermal-model restart test timed out" >&2; kill -TERM $$ ) & watchdog=$!
stop_watchdog() {
  local sleeper
  sleeper=$(pgrep -P "$watchdog" || true)
  kill "$watchdog" $sleeper 2>/dev/null || true
}
trap 'stop_watchdog; finish' EXIT

sql() { psql -X -At -v ON_ERROR_STOP=1 "$DATABASE_URL" -c "$1"; }
registered_count() {
  sql "select count(*) from registrations r join scans s using (scan_id) where s.mission_id = '$1' and r.passed"
}
modelled_count() { sql "select coalesce(max(scans), 0) from plane_models where mission_id = '$1'"; }

# start_mission NAME: an agent for a robot of its own on the world and seed, and a mission for it; prints its id.
start_mission() {
  local robot=$1
  stack_robot_token "$robot" || fail "no robot token for $robot"
  stack_service agent --gateway "127.0.0.1:$MISSION_PORT" --world "$world" --seed "$seed" \
    --spool-dir "$RUN_DIR/spool-$robot" --robot-name "$robot" --max-idle-s 600
  mv "$RUN_DIR/pids/agent" "$RUN_DIR/pids/agent-$robot"
  "$VANTAGE_BIN/vantage-ctl" create-mission --fleet "127.0.0.1:$MISSION_PORT" --robot-name "$robot" \
    --name "planes-$robot" --timeout-s 60
}
watch_mission() {
  "$VANTAGE_BIN/vantage-ctl" watch --fleet "127.0.0.1:$MISSION_PORT" --mission "$1" --timeout-s 900 \
    >"$RUN_DIR/watch-$1.log" || { tail -20 "$RUN_DIR/watch-$1.log"; fail "mission $1 did not complete"; }
  tail -2 "$RUN_DIR/watch-$1.log"
}
stop_agent() {
  local pid
  pid=$(cat "$RUN_DIR/pids/agent-$1" 2>/dev/null) || return 0
  kill -TERM "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}

stack_start || fail "the stack did not start"

echo "== reference: an uninterrupted mission on world '$world', seed $seed"
reference=$(start_mission planes-reference) || fail "could not create the reference mission"
watch_mission "$reference"
stop_agent planes-reference

echo "== the same world and seed, the thermal-model service killed mid-mission"
interrupted=$(start_mission planes-interrupted) || fail "could not create the second mission"
for _ in $(seq 1 2400); do
  [ "$(modelled_count "$interrupted")" -ge 2 ] && break
  sleep 0.25
done
[ "$(modelled_count "$interrupted")" -ge 2 ] || fail "no planes of two scans after 10 minutes"
stack_kill thermal-model
echo "killed vantage-thermal-model with $(registered_count "$interrupted") scans registered, \
$(modelled_count "$interrupted") modelled"
# The robot's next scan is registered without the service; its plan step waits for it (the calls are retried with
# backoff, about 16 s in all, before the step is put off and tried again).
for _ in $(seq 1 600); do
  grep -q "event=step_postponed mission=$interrupted" "$RUN_DIR/logs/mission.log" && break
  sleep 0.2
done
grep -q "event=step_postponed mission=$interrupted" "$RUN_DIR/logs/mission.log" \
  || fail "the mission service did not postpone a plan step while the thermal-model service was down"
last=$(sql "select coalesce(max(s.sequence), 0) from registrations r join scans s using (scan_id)
            where s.mission_id = '$interrupted' and r.passed")
[ "$(sql "select count(*) from plans where mission_id = '$interrupted' and after_scan = $last")" = 0 ] \
  || fail "scan $last was planned after while the thermal-model service was down"
echo "scan $last is registered and its plan step postponed while the service is down"
stack_start_thermal_model
stack_wait_listening thermal-model 2 || fail "vantage-thermal-model did not restart"
watch_mission "$interrupted"
stop_agent planes-interrupted

echo "== the restarted service was re-sent what it lost; the planes hold every scan"
grep -q "event=thermal_model_resync mission=$interrupted\|mission=$interrupted event=thermal_model_resync" \
  "$RUN_DIR/logs/mission.log" || fail "no resync of the restarted thermal-model service in the mission log"
for mission in "$reference" "$interrupted"; do
  registered=$(registered_count "$mission")
  modelled=$(modelled_count "$mission")
  [ "$modelled" = "$registered" ] || fail "mission $mission: $registered scans registered, planes of $modelled"
  echo "mission $mission: $registered scans registered and modelled"
done

echo "== the final planes of both missions, over the fleet API"
for mission in "$reference" "$interrupted"; do
  "$VANTAGE_BIN/vantage-eval" --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission" --world "$world" \
    --seed "$seed" --visible false --out "$RUN_DIR/result-$mission" >"$RUN_DIR/eval-$mission.log" \
    || fail "vantage-eval of $mission"
  grep "^planes:" "$RUN_DIR/eval-$mission.log" || true
  for file in planes.json planes.obj; do
    [ -s "$RUN_DIR/result-$mission/$file" ] || fail "vantage-eval wrote no $file for $mission"
  done
done
python3 tests/integration/compare_planes.py "$RUN_DIR/result-$reference/planes.json" \
  "$RUN_DIR/result-$interrupted/planes.json" || fail "the interrupted mission's planes differ from the reference's"
echo "PASS: thermal-model restart test"
