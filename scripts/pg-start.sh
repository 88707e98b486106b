#!/usr/bin/env bash
# Starts a throwaway PostgreSQL cluster in DIR on a free loopback port and prints its connection URL.
# Every connection, TCP or Unix socket, needs the role's password (scram-sha-256, never `trust`): a random one made at
# initdb and kept in DIR/pgpass (mode 0600, the caller's), which the URL names as libpq's passfile, so the password is
# on no command line and in no URL.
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
passfile="$dir/pgpass"
if [ ! -f "$dir/data/PG_VERSION" ]; then
  password=$(od -An -N24 -tx1 /dev/urandom | tr -d ' \n')
  # initdb reads the password from a file the cluster's owner can read, removed straight after.
  pwfile="$dir/initdb-password"
  (umask 077 && printf '%s\n' "$password" >"$pwfile")
  [ "$(id -u)" -eq 0 ] && chown postgres "$pwfile"
  if ! "${as_owner[@]}" "$bin/initdb" -D "$dir/data" -U vantage --pwfile="$pwfile" --auth=scram-sha-256 -E UTF8 \
    >"$dir/initdb.log" 2>&1; then
    rm -f "$pwfile"
    cat "$dir/initdb.log" >&2
    exit 1
  fi
  rm -f "$pwfile"
  (umask 077 && printf '*:*:*:vantage:%s\n' "$password" >"$passfile")
fi
[ -f "$passfile" ] || { echo "pg-start: $dir holds a cluster without its password file $passfile" >&2; exit 1; }
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/postgres.log" -w -t 60 \
  -o "-c listen_addresses=127.0.0.1 -p $port -k $dir -c fsync=on -c max_connections=100" start >/dev/null \
  || { cat "$dir/postgres.log" >&2; exit 1; }
echo "$port" >"$dir/port"
PGPASSFILE="$passfile" "$bin/createdb" -h 127.0.0.1 -p "$port" -U vantage vantage 2>/dev/null || true
echo "postgresql://vantage@127.0.0.1:$port/vantage?passfile=$passfile"
