#!/usr/bin/env bash
# The dashboard in a real browser against the real stack: PostgreSQL, registration, planner and mission services on
# loopback, the mission service with an operator token serving web/dist, one simulated robot scanning two_rooms.
# tests/web/dashboard.test.mjs opens the page in Debian's chromium (playwright-core) while the mission runs and
# checks what it shows against the REST API (see that file's header). With --thermal the robot has MoPATD's thermal
# camera and calibration targets: a calibration mission first, then the mission, whose thermal cloud the page colours.
# Usage: tests/web/dashboard_test.sh BIN_DIR [--thermal]
set -euo pipefail
cd "$(dirname "$0")/../.."
export VANTAGE_BIN=$(realpath "${1:?usage: dashboard_test.sh BIN_DIR [--thermal]}")
thermal=0
agent_options=(--thermal false)
if [ "${2:-}" = "--thermal" ]; then
  thermal=1
  agent_options=(--thermal true --calibration-targets true)
fi
RUN_DIR=$(mktemp -d "${TMPDIR:-/tmp}/vantage-web.XXXXXX")
export RUN_DIR
source scripts/stack.sh

fail() {
  echo "FAIL: $*" >&2
  for log in "$RUN_DIR"/logs/*.log; do echo "--- tail of $log" >&2; tail -10 "$log" >&2; done
  exit 1
}
finish() {
  stack_stop
  if [ -n "${KEEP_RUN_DIR:-}" ]; then echo "run folder kept: $RUN_DIR"; else rm -rf "$RUN_DIR"; fi
}
# Bounded in time: the whole test stops itself after 5 minutes (9 with --thermal) (the orphaned sleep is killed with the watchdog).
( sleep $((thermal ? 540 : 300)); echo "FAIL: dashboard test timed out" >&2; kill -TERM $$ ) & watchdog=$!
stop_watchdog() {
  local sleeper
  sleeper=$(pgrep -P "$watchdog" || true)
  kill "$watchdog" $sleeper 2>/dev/null || true
}
trap 'stop_watchdog; finish' EXIT

[ -x /usr/bin/chromium ] || fail "chromium is not installed (scripts/install-deps.sh installs it)"
# `make test` builds the dashboard and installs the test's client first; run alone (ctest), the test does it.
[ -d web/node_modules ] || (cd web && npm ci --no-audit --no-fund --loglevel=error)
[ -f web/dist/index.html ] || (cd web && npm run --silent build)
[ -d tests/web/node_modules ] || (cd tests/web && npm ci --no-audit --no-fund --loglevel=error)

# Fresh random tokens per run, as the demo makes them (stack.sh: a bootstrap admin token, then an operator and a robot
# token made with it); the service keeps only their digests.
HTTP_PORT=$(stack_free_port)
export VANTAGE_HTTP_LISTEN="127.0.0.1:$HTTP_PORT" VANTAGE_WEB_DIR="$PWD/web/dist"
stack_start || fail "the stack did not start"
grep -q "event=http_listening" "$RUN_DIR/logs/mission.log" || fail "the mission service does not serve HTTP"
stack_robot_token web-robot || fail "no robot token made"

stack_service agent --gateway "127.0.0.1:$MISSION_PORT" --world two_rooms --seed 1 \
  --spool-dir "$RUN_DIR/spool" --robot-name web-robot --max-idle-s 120 "${agent_options[@]}"
if [ "$thermal" = 1 ]; then
  # The same agent then takes the mission: it keeps serving after the calibration mission is done.
  "$VANTAGE_BIN/vantage-ctl" calibrate --fleet "127.0.0.1:$MISSION_PORT" --robot-name web-robot --timeout-s 180 \
    || fail "the calibration mission failed"
fi
mission_id=$("$VANTAGE_BIN/vantage-ctl" create-mission --fleet "127.0.0.1:$MISSION_PORT" --robot-name web-robot \
  --name web-dashboard --timeout-s 60) || fail "could not create the mission"
echo "mission $mission_id; dashboard on 127.0.0.1:$HTTP_PORT"

VANTAGE_DASHBOARD="http://127.0.0.1:$HTTP_PORT" VANTAGE_TOKEN="$(cat "$VANTAGE_TOKEN_FILE")" VANTAGE_MISSION="$mission_id" \
  VANTAGE_THERMAL="$thermal" VANTAGE_SCREENSHOT="${VANTAGE_SCREENSHOT:-}" node --test --test-reporter=spec tests/web/ \
  || fail "dashboard checks"
echo "PASS: dashboard test"
