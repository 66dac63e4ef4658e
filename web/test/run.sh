#!/usr/bin/env bash
# Installs what the web client's tests need and runs them against a built server binary.
#
#   bash web/test/run.sh path/to/sodasumo-server
#
# With SODASUMO_CONTRACT_DIR set (scripts/test.sh sets it), the tests record every exchange with
# the server there, and test/contract/ then checks them, and those the ctest suites recorded, against
# docs/openapi.yaml.
#
# Needs: node >= 20 and npm (apt: nodejs npm; Debian 12 ships 18, so use a newer node there), Chromium at /usr/bin/chromium (apt: chromium; no
# browser is downloaded), the npm packages of web/package-lock.json (playwright-core, the OpenAPI validators, ajv), installed by
# npm ci whenever the lock file differs from the one node_modules was installed from.
# Screenshots go to build/web-screenshots/ (or $WEB_SCREENSHOTS).
set -euo pipefail

web=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-${SODASUMO_SERVER_BIN:-}}
if [[ -z "$bin" || ! -x "$bin" ]]; then
  echo "usage: $0 path/to/sodasumo-server" >&2
  exit 2
fi
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")

as_root() { if [[ $(id -u) -eq 0 ]]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else "$@"; fi; }
apt_install() {
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$@" \
    || { as_root apt-get update && as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$@"; }
}

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then apt_install nodejs npm; fi
node_major=$(node -p 'process.versions.node.split(".")[0]')
if (( node_major < 20 )); then echo "node $(node --version) is too old: playwright-core needs node >= 20" >&2; exit 1; fi
chromium=${CHROMIUM:-/usr/bin/chromium}
if [[ ! -x "$chromium" ]]; then apt_install chromium; fi

cd "$web"
# node_modules keeps a copy of the lock it was installed from: any change to the lock reinstalls.
if ! cmp -s package-lock.json node_modules/.installed-package-lock.json; then
  npm ci --no-audit --no-fund --loglevel=error
  cp package-lock.json node_modules/.installed-package-lock.json
fi

export SODASUMO_SERVER_BIN="$bin" CHROMIUM="$chromium"
node --test --test-concurrency=1 test/*.test.mjs
if [[ -n "${SODASUMO_CONTRACT_DIR:-}" ]]; then
  node --test test/contract/*.test.mjs
fi
