#!/usr/bin/env bash
# Sets up and runs every test: the CI build (warnings are errors) with its
# tests, the web client's tests in headless Chromium against that build's
# server, the contract tests (every answer those tests got, checked against
# docs/openapi.yaml), the same C++ tests under ASan+UBSan, and short fuzzing
# runs of the model loader and of the server's request handling. This is what .ci/run
# calls. FUZZ_SECONDS (default 30) and HTTP_FUZZ_SECONDS (default 60) set the last.
set -euo pipefail
cd "$(dirname "$0")/.."

# stage NAME COMMAND...: runs one stage and prints its wall time, one line, so
# a CI log shows where the time goes (README.md, Tests, has the usual figures).
stage() {
  local name=$1 start=$SECONDS
  shift
  "$@"
  echo "stage $name: $((SECONDS - start)) s"
}

stage setup bash scripts/setup.sh --test

# A real PostgreSQL 15 for the tests that run against it (they skip without it).
bash scripts/postgres.sh start --fast
trap 'bash scripts/postgres.sh stop' EXIT
export SODASUMO_TEST_POSTGRES="$(bash scripts/postgres.sh url)"

# configure_and_build PRESET: a stage of its own for each build.
configure_and_build() { cmake --preset "$1" >/dev/null && cmake --build --preset "$1"; }

stage ci-build configure_and_build ci
# The server tests and the web tests record every exchange with the server
# here; web/test/run.sh then checks them all against docs/openapi.yaml (the
# contract tests, web/test/contract/), and fails on a violation.
export SODASUMO_CONTRACT_DIR="$PWD/build/ci/contract"
rm -rf "$SODASUMO_CONTRACT_DIR"
stage ci-test ctest --preset ci

stage web-test bash web/test/run.sh build/ci/server/sodasumo-server
unset SODASUMO_CONTRACT_DIR

stage asan-build configure_and_build asan
stage asan-test ctest --preset asan

stage fuzz bash fuzz/run.sh "${FUZZ_SECONDS:-30}" "${HTTP_FUZZ_SECONDS:-60}"
