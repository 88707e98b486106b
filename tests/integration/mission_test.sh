#!/usr/bin/env bash
# The whole stack on loopback with a real PostgreSQL: one simulated robot scans the built-in world autonomously.
# Asserts: every server answers health + reflection to an independent client (grpc-js); the mission completes even
# though the mission service is killed (SIGKILL) mid-mission and restarted; no acknowledged scan is lost; every scan,
# pose and plan is in the database; registration error and coverage against the simulator's ground truth.
# Usage: tests/integration/mission_test.sh BIN_DIR [WORLD] [SEED]
set -euo pipefail
cd "$(dirname "$0")/../.."
export VANTAGE_BIN=$(realpath "${1:?usage: mission_test.sh BIN_DIR [WORLD] [SEED]}")
world=${2:-two_rooms}
seed=${3:-7}
RUN_DIR=$(mktemp -d "${TMPDIR:-/tmp}/vantage-it.XXXXXX")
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
trap finish EXIT
# Bounded in time: the whole test stops itself after 20 minutes.
# The watchdog's sleep is killed with it: an orphaned sleep would hold ctest's output pipe open for 20 minutes.
( sleep 1200; echo "FAIL: integration test timed out" >&2; kill -TERM $$ ) & watchdog=$!
stop_watchdog() {
  local sleeper
  sleeper=$(pgrep -P "$watchdog" || true)
  kill "$watchdog" $sleeper 2>/dev/null || true
}
trap 'stop_watchdog; finish' EXIT

sql() { psql -X -At -v ON_ERROR_STOP=1 "$DATABASE_URL" -c "$1"; }

stack_start || fail "the stack did not start"

echo "== health and reflection, asked by grpc-js"
# `make test` runs npm ci first; run alone (ctest), the test fetches its client the same way.
[ -d tests/node/node_modules ] || (cd tests/node && npm ci --no-audit --no-fund --loglevel=error)
VANTAGE_SERVERS="mission=127.0.0.1:$MISSION_PORT,registration=127.0.0.1:$REGISTRATION_PORT,nbv=127.0.0.1:$NBV_PORT,\
thermal-model=127.0.0.1:$THERMAL_MODEL_PORT" \
  node --test tests/node/ || fail "health/reflection check"

echo "== mission on world '$world', seed $seed"
stack_robot_token it-robot || fail "no robot token made"
stack_service agent --gateway "127.0.0.1:$MISSION_PORT" --world "$world" --seed "$seed" \
  --spool-dir "$RUN_DIR/spool" --robot-name "it-robot" --max-idle-s 300
mission_id=$("$VANTAGE_BIN/vantage-ctl" create-mission --fleet "127.0.0.1:$MISSION_PORT" --robot-name it-robot \
  --name integration --timeout-s 60) || fail "could not create the mission"
echo "mission $mission_id"

# Crash the mission service once the second scan is durable, while it registers or plans, then start it again.
for _ in $(seq 1 1200); do
  stored=$(sql "select count(*) from scans where mission_id = '$mission_id' and complete")
  [ "$stored" -ge 2 ] && break
  sleep 0.25
done
[ "$stored" -ge 2 ] || fail "fewer than 2 scans stored after 5 minutes"
stack_kill mission
stored_before=$(sql "select count(*) from scans where mission_id = '$mission_id' and complete")
echo "killed the mission service with $stored_before scans stored; restarting it"
sleep 1
stack_start_mission
stack_wait_listening mission 2 || fail "the mission service did not restart"

"$VANTAGE_BIN/vantage-ctl" watch --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission_id" --timeout-s 900 \
  >"$RUN_DIR/watch.log" || { tail -20 "$RUN_DIR/watch.log"; fail "the mission did not complete"; }
tail -3 "$RUN_DIR/watch.log"

echo "== nothing acknowledged is lost; every scan, pose and plan is in the database"
stored_after=$(sql "select count(*) from scans where mission_id = '$mission_id' and complete")
[ "$stored_after" -ge "$stored_before" ] || fail "scans lost: $stored_before before the crash, $stored_after after"
acknowledged=$(grep -c "event=scan_acknowledged" "$RUN_DIR/logs/agent.log" || true)
[ "$acknowledged" -ge 3 ] || fail "the agent had only $acknowledged scans acknowledged"
for scan_id in $(grep -o "event=scan_acknowledged scan=[0-9a-f-]*" "$RUN_DIR/logs/agent.log" | sed 's/.*scan=//'); do
  [ "$(sql "select count(*) from scans where scan_id = '$scan_id' and complete")" = 1 ] \
    || fail "acknowledged scan $scan_id is not in the database"
done
incomplete=$(sql "select count(*) from scans where mission_id = '$mission_id' and not complete")
[ "$incomplete" = 0 ] || fail "$incomplete scans were left incomplete"
unregistered=$(sql "select count(*) from scans s where s.mission_id = '$mission_id'
                    and not exists (select 1 from registrations r where r.scan_id = s.scan_id)")
[ "$unregistered" = 0 ] || fail "$unregistered stored scans have no registration"
plans=$(sql "select count(*) from plans where mission_id = '$mission_id'")
registered=$(sql "select count(*) from registrations r join scans s using (scan_id)
                  where s.mission_id = '$mission_id' and r.passed")
[ "$plans" -ge "$registered" ] || fail "$registered registered scans but only $plans plans"
echo "scans stored $stored_after, registered $registered, plans $plans, acknowledged by the agent $acknowledged"

echo "== accuracy and coverage against ground truth"
"$VANTAGE_BIN/vantage-eval" --fleet "127.0.0.1:$MISSION_PORT" --mission "$mission_id" --world "$world" \
  --seed "$seed" --out "$RUN_DIR/result" --require-coverage 0.85 --max-error-m 0.02 --max-error-deg 0.2 \
  || fail "ground-truth thresholds not met"
for file in summary.json combined.ply scans.csv planes.json planes.obj; do
  [ -s "$RUN_DIR/result/$file" ] || fail "vantage-eval wrote no $file"
done
echo "PASS: integration mission test"
