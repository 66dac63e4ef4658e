#!/usr/bin/env bash
# Sets up, builds (Release) and runs the demo: validates the project's own
# models, then plays a small round-robin among them and writes a replay and a
# picture of the best bout to out/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec bash scripts/demo.sh build/release/cli/sodasumo
