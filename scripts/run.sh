#!/usr/bin/env bash
# Sets up, builds (Release) and runs the tournament server on
# http://127.0.0.1:8080 with the project's own models uploaded by the house
# account, the ladder running and the web client at /. The database is ./sodasumo.db (kept between
# runs; SODASUMO_DB changes it). Ctrl-C stops it cleanly.
# While it runs, the ladder's progress line (`sodasumo ladder`'s last line) is
# printed when it changes state and every 30 s while the ladder is busy; once
# every pairing is played it says so and goes quiet with the ladder.
# Extra arguments go to sodasumo-server (see docs/server.md).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target sodasumo-server sodasumo
url="http://${SODASUMO_LISTEN:-127.0.0.1:8080}"
echo "run: serving on $url (open it in a browser, or try build/release/cli/sodasumo ladder)" >&2

# Runs beside the server (it becomes the server's child at the exec below) and
# ends when the server does. A server that is not up yet, or that has no
# progress to show, prints nothing.
watch_ladder() {
  local server=$1 last_state="" last_print=0 line state
  while kill -0 "$server" 2>/dev/null; do
    sleep 5
    line=$(build/release/cli/sodasumo ladder --limit 1 --server "$url" 2>/dev/null | tail -n 1) || continue
    [[ $line == "ladder ("* ]] || continue
    state=${line##*, }
    if [[ $state != "$last_state" ]] || { [[ $state == busy ]] && (( SECONDS - last_print >= 30 )); }; then
      if [[ $state == idle ]]; then
        echo "run: $line; the ladder is quiet until a model is uploaded or retired" >&2
      else
        echo "run: $line" >&2
      fi
      last_state=$state
      last_print=$SECONDS
    fi
  done
}
watch_ladder $$ &
exec build/release/server/sodasumo-server --seed-models models --web-root web "$@"
