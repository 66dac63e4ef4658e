#!/usr/bin/env bash
# A throwaway PostgreSQL 15 for the tests and the benchmarks (Debian's
# postgresql-15, installed by scripts/setup.sh --test):
#   scripts/postgres.sh start [--fast]   initdb in a temporary folder and start it
#   scripts/postgres.sh url              print its libpq URL (postgresql://...)
#   scripts/postgres.sh stop             stop it and delete the folder
# It listens on a unix socket inside its folder only (no TCP port to collide
# on), trusts local connections, and has one database, `sodasumo`. PostgreSQL
# refuses to run as root, so as root (CI) it runs as the system user
# sodasumo-pg, created on first use. --fast turns fsync off: for tests, whose
# data is thrown away; benchmarks run without it, so commits are durable.
# The folder is SODASUMO_PG_DIR, by default one per checkout under $TMPDIR.
set -euo pipefail

bin=/usr/lib/postgresql/15/bin
repo=$(cd "$(dirname "$0")/.." && pwd)
dir=${SODASUMO_PG_DIR:-${TMPDIR:-/tmp}/sodasumo-pg-$(printf '%s' "$repo" | cksum | cut -d' ' -f1)}
user=sodasumo-pg

as_owner() {
  if [[ $(id -u) -eq 0 ]]; then runuser -u "$user" -- "$@"; else "$@"; fi
}
url() { printf 'postgresql://sodasumo@/sodasumo?host=%s&port=5432\n' "$dir/run"; }
running() { [[ -d $dir/data ]] && as_owner "$bin/pg_ctl" -D "$dir/data" status >/dev/null 2>&1; }

case "${1:-}" in
  start)
    if running; then exit 0; fi
    [[ -x $bin/initdb ]] || { echo "postgres.sh: $bin/initdb is missing: run scripts/setup.sh --test" >&2; exit 1; }
    if [[ $(id -u) -eq 0 ]] && ! id "$user" >/dev/null 2>&1; then
      useradd --system --no-create-home --shell /usr/sbin/nologin "$user"
    fi
    rm -rf "$dir"
    mkdir -p "$dir/run"
    [[ $(id -u) -ne 0 ]] || chown -R "$user" "$dir"
    as_owner "$bin/initdb" -D "$dir/data" -U sodasumo --auth=trust -E UTF8 --locale=C.UTF-8 >"$dir/initdb.log"
    options="-k $dir/run -c listen_addresses= -p 5432 -c max_connections=200"
    [[ "${2:-}" != --fast ]] || options+=" -c fsync=off -c synchronous_commit=off -c full_page_writes=off"
    as_owner "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -o "$options" -w start >/dev/null
    "$bin/createdb" -h "$dir/run" -p 5432 -U sodasumo sodasumo
    ;;
  url)
    running || { echo "postgres.sh: no PostgreSQL is running in $dir: run scripts/postgres.sh start" >&2; exit 1; }
    url
    ;;
  stop)
    if running; then as_owner "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null; fi
    rm -rf "$dir"
    ;;
  *)
    echo "usage: scripts/postgres.sh start [--fast] | url | stop" >&2
    exit 2
    ;;
esac
