# Starts and stops the Vantage stack on loopback: a throwaway PostgreSQL cluster and one process per service.
# Sourced by scripts/demo.sh and tests/integration/*.sh.  Needs VANTAGE_BIN (the build's bin folder) and RUN_DIR.
# Every server listens on 127.0.0.1 only, on ports picked free at start. The services accept only the mission
# service's calls: a fresh random service token, in a 0600 file of the run folder, reaches every process through
# VANTAGE_SERVICE_TOKEN_FILE (the file's path, not the token, is what the environment and `ps` show).

stack_free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# stack_service NAME ARGS...: starts build/bin/vantage-NAME in the background, logging to RUN_DIR/logs/NAME.log.
stack_service() {
  local name=$1
  shift
  "$VANTAGE_BIN/vantage-$name" "$@" >>"$RUN_DIR/logs/$name.log" 2>&1 &
  echo $! >"$RUN_DIR/pids/$name"
}

# stack_wait_listening NAME: waits until the service logs that it listens (it logs this after binding its port).
stack_wait_listening() {
  local name=$1 log="$RUN_DIR/logs/$1.log" pid
  pid=$(cat "$RUN_DIR/pids/$name")
  for _ in $(seq 1 300); do
    if grep -q "event=listening" "$log" 2>/dev/null && [ "$(grep -c 'event=listening' "$log")" -ge "${2:-1}" ]; then
      return 0
    fi
    kill -0 "$pid" 2>/dev/null || { echo "vantage-$name exited at start; its log:" >&2; tail -20 "$log" >&2; return 1; }
    sleep 0.1
  done
  echo "vantage-$name did not start listening within 30 s" >&2
  return 1
}

stack_start_mission() {
  stack_service mission --listen "127.0.0.1:$MISSION_PORT" --database-url "$DATABASE_URL" \
    --registration "127.0.0.1:$REGISTRATION_PORT" --planner "127.0.0.1:$NBV_PORT" \
    --thermal-model "127.0.0.1:$THERMAL_MODEL_PORT" ${STACK_CLIENT_TLS[@]+"${STACK_CLIENT_TLS[@]}"}
}

# The building model's service on its port (again, after stack_kill thermal-model: the mission service re-sends it
# the scans it lacks).
stack_start_thermal_model() {
  stack_service thermal-model --listen "127.0.0.1:$THERMAL_MODEL_PORT" ${STACK_SERVER_TLS[@]+"${STACK_SERVER_TLS[@]}"}
}

# The stack's tokens (DESIGN §7), none of them on a command line (`ps` shows those): a random bootstrap admin token in
# a 0600 file the mission service reads at start-up; with it, once the service listens, vantage-ctl makes an operator
# token (VANTAGE_TOKEN_FILE: what vantage-ctl and vantage-eval present from then on) and, per robot, a robot token
# (stack_robot_token).
stack_make_admin_token() {
  mkdir -p "$RUN_DIR/secrets"
  chmod 700 "$RUN_DIR/secrets"
  (umask 077 && od -An -N32 -tx1 /dev/urandom | tr -d ' \n' | sed 's/^/vtk_/' >"$RUN_DIR/secrets/admin.token")
  export VANTAGE_ADMIN_TOKEN_FILE="$RUN_DIR/secrets/admin.token"
}

# stack_make_token FILE ROLE [OPTION...]: a token of ROLE made with the admin token, written to FILE (mode 0600).
stack_make_token() {
  local file=$1 role=$2
  shift 2
  VANTAGE_TOKEN_FILE="$VANTAGE_ADMIN_TOKEN_FILE" "$VANTAGE_BIN/vantage-ctl" token create \
    --fleet "127.0.0.1:$MISSION_PORT" --role "$role" --label "stack $RUN_DIR" --out "$file" "$@" 2>>"$RUN_DIR/logs/tokens.log"
}

# stack_robot_token NAME: the robot NAME's token (the robot registered now) in RUN_DIR/secrets/robot-NAME.token,
# exported as VANTAGE_ROBOT_TOKEN_FILE for the agent started next.
stack_robot_token() {
  local file="$RUN_DIR/secrets/robot-$1.token"
  [ -f "$file" ] || stack_make_token "$file" robot --robot-name "$1" || return 1
  export VANTAGE_ROBOT_TOKEN_FILE="$file"
}

# With VANTAGE_STACK_TLS=true the mission service reaches registration, nbv and thermal-model over TLS: a throwaway
# CA and a certificate for 127.0.0.1, made with openssl in RUN_DIR/tls. (The mission service's own port, which the
# robot and vantage-ctl dial, stays plaintext.)
STACK_SERVER_TLS=()
STACK_CLIENT_TLS=()
stack_tls() {
  local dir="$RUN_DIR/tls"
  mkdir -p "$dir"
  (
    cd "$dir" && umask 077 &&
      openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -keyout ca.key -out ca.pem -days 2 \
        -subj "/CN=Vantage stack CA" &&
      openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -keyout server.key -out server.csr \
        -subj "/CN=localhost" &&
      printf 'subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth\n' >server.ext &&
      openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 2 -out server.pem \
        -extfile server.ext
  ) >"$RUN_DIR/logs/tls.log" 2>&1 || { echo "stack: could not make the TLS certificates" >&2; return 1; }
  STACK_SERVER_TLS=(--tls-cert-file "$dir/server.pem" --tls-key-file "$dir/server.key")
  STACK_CLIENT_TLS=(--tls-ca-file "$dir/ca.pem")
}

# stack_service_token: writes a fresh 256-bit token to RUN_DIR/service-token (mode 0600) and exports its path.
stack_service_token() {
  (umask 077 && od -An -N32 -tx1 /dev/urandom | tr -d ' \n' >"$RUN_DIR/service-token")
  export VANTAGE_SERVICE_TOKEN_FILE="$RUN_DIR/service-token"
}
# Reflection lists every method to any caller, so the binaries serve it only when asked: this loopback stack asks
# (tests/node checks it on every server; grpcurl works against the demo). VANTAGE_REFLECTION=false turns it off.
export VANTAGE_REFLECTION=${VANTAGE_REFLECTION:-true}

stack_start() {
  mkdir -p "$RUN_DIR/logs" "$RUN_DIR/pids"
  stack_make_admin_token
  stack_service_token
  if [ "${VANTAGE_STACK_TLS:-false}" = true ]; then stack_tls || return 1; fi
  PG_DIR=$(mktemp -d "${TMPDIR:-/tmp}/vantage-pg.XXXXXX")
  DATABASE_URL=$(scripts/pg-start.sh "$PG_DIR") || return 1
  REGISTRATION_PORT=$(stack_free_port)
  NBV_PORT=$(stack_free_port)
  THERMAL_MODEL_PORT=$(stack_free_port)
  MISSION_PORT=$(stack_free_port)
  # The mission service serves REST whenever it has a token, so its HTTP port too is a free one unless the caller
  # (the demo, the dashboard test) chose it: two stacks side by side must not both ask for the default.
  VANTAGE_HTTP_LISTEN=${VANTAGE_HTTP_LISTEN:-127.0.0.1:$(stack_free_port)}
  export DATABASE_URL REGISTRATION_PORT NBV_PORT THERMAL_MODEL_PORT MISSION_PORT PG_DIR VANTAGE_HTTP_LISTEN
  stack_service registration --listen "127.0.0.1:$REGISTRATION_PORT" ${STACK_SERVER_TLS[@]+"${STACK_SERVER_TLS[@]}"}
  stack_service nbv --listen "127.0.0.1:$NBV_PORT" ${STACK_SERVER_TLS[@]+"${STACK_SERVER_TLS[@]}"}
  stack_start_thermal_model
  stack_start_mission
  stack_wait_listening registration && stack_wait_listening nbv && stack_wait_listening thermal-model &&
    stack_wait_listening mission || return 1
  stack_make_token "$RUN_DIR/secrets/operator.token" operator || { echo "no operator token made" >&2; return 1; }
  export VANTAGE_TOKEN_FILE="$RUN_DIR/secrets/operator.token"
}

# stack_kill NAME: kills a service at once (SIGKILL), as a crash would.
stack_kill() {
  local pid
  pid=$(cat "$RUN_DIR/pids/$1" 2>/dev/null) || return 0
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null || true
}

stack_stop() {
  local name pid
  for name in agent mission thermal-model nbv registration; do
    pid=$(cat "$RUN_DIR/pids/$name" 2>/dev/null) || continue
    kill -TERM "$pid" 2>/dev/null || true
  done
  for name in agent mission thermal-model nbv registration; do
    pid=$(cat "$RUN_DIR/pids/$name" 2>/dev/null) || continue
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$RUN_DIR/pids/$name"
  done
  if [ -n "${PG_DIR:-}" ]; then
    scripts/pg-stop.sh "$PG_DIR"
    rm -rf "$PG_DIR"
    PG_DIR=""
  fi
}
