#!/usr/bin/env bash
# Starts a throwaway PostgreSQL cluster in DIR on a free loopback port and prints its connection URL.
# PostgreSQL refuses to run as root, so as root the cluster belongs to the 'postgres' system user.
# Usage: scripts/pg-start.sh DIR      (stop it with scripts/pg-stop.sh DIR)
set -euo pipefail
dir=$(realpath -m "${1:?usage: pg-start.sh DIR}")
bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1)
[ -x "$bin/initdb" ] || { echo "pg-start: PostgreSQL server binaries not found (install 'postgresql')" >&2; exit 1; }

as_owner=()
if [ "$(id -u)" -eq 0 ]; then as_owner=(runuser -u postgres --); fi

mkdir -p "$dir"
[ "$(id -u)" -eq 0 ] && chown postgres "$dir"
if [ ! -f "$dir/data/PG_VERSION" ]; then
  "${as_owner[@]}" "$bin/initdb" -D "$dir/data" -U vantage --auth=trust -E UTF8 >"$dir/initdb.log" 2>&1 \
    || { cat "$dir/initdb.log" >&2; exit 1; }
fi
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/postgres.log" -w -t 60 \
  -o "-c listen_addresses=127.0.0.1 -p $port -k $dir -c fsync=on -c max_connections=100" start >/dev/null \
  || { cat "$dir/postgres.log" >&2; exit 1; }
echo "$port" >"$dir/port"
"$bin/createdb" -h 127.0.0.1 -p "$port" -U vantage vantage 2>/dev/null || true
echo "postgresql://vantage@127.0.0.1:$port/vantage"
