#!/usr/bin/env bash
# Sets up, builds (Release) and runs the tournament server on
# http://127.0.0.1:8080 with the project's own models uploaded by the house
# account, the ladder running and the web client at /. The database is ./sodasumo.db (kept between
# runs; SODASUMO_DB changes it). Ctrl-C stops it cleanly.
# Extra arguments go to sodasumo-server (see docs/server.md).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target sodasumo-server sodasumo
echo "run: serving on http://${SODASUMO_LISTEN:-127.0.0.1:8080} (open it in a browser, or try" \
     "build/release/cli/sodasumo ladder)" >&2
exec build/release/server/sodasumo-server --seed-models models --web-root web "$@"
