#!/usr/bin/env bash
# Installs what SodaSumo needs on Debian 12 (run as root, or with sudo available).
# Idempotent: installs only what is missing, so a second run costs a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libpugixml-dev nlohmann-json3-dev libcli11-dev libxxhash-dev libexpected-dev
  libspdlog-dev libfmt-dev
  libboost1.81-dev libboost-url1.81-dev libsqlitecpp-dev libsqlite3-dev libssl-dev sqlite3
  libpq-dev  # the PostgreSQL backend (--db postgresql://...)
  libgtest-dev libbenchmark-dev
  ca-certificates  # the system CA store https imports verify against (POST /api/models/import)
  python3-dev python3-pybind11 python3-numpy python3-pytest  # the Python module (python/)
)
if [[ "${1:-}" == "--test" ]]; then
  packages+=(clang libclang-rt-14-dev wrk)  # the libFuzzer target; wrk for the server benchmarks
  packages+=(postgresql-15)  # the real PostgreSQL the tests run against (scripts/postgres.sh)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
