#!/usr/bin/env bash
# Sets up and runs every test: the CI build (warnings are errors) with its
# tests, the web client's tests in headless Chromium against that build's
# server, the contract tests (every answer those tests got, checked against
# docs/openapi.yaml), the same C++ tests under ASan+UBSan, and short fuzzing
# runs of the model loader and of the server's request handling. This is what .ci/run
# calls. FUZZ_SECONDS (default 30) and HTTP_FUZZ_SECONDS (default 60) set the last.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh --test

# A real PostgreSQL 15 for the tests that run against it (they skip without it).
bash scripts/postgres.sh start --fast
trap 'bash scripts/postgres.sh stop' EXIT
export SODASUMO_TEST_POSTGRES="$(bash scripts/postgres.sh url)"

cmake --preset ci >/dev/null
cmake --build --preset ci
# The server tests and the web tests record every exchange with the server
# here; web/test/run.sh then checks them all against docs/openapi.yaml (the
# contract tests, web/test/contract/), and fails on a violation.
export SODASUMO_CONTRACT_DIR="$PWD/build/ci/contract"
rm -rf "$SODASUMO_CONTRACT_DIR"
ctest --preset ci

bash web/test/run.sh build/ci/server/sodasumo-server
unset SODASUMO_CONTRACT_DIR

cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan

bash fuzz/run.sh "${FUZZ_SECONDS:-30}" "${HTTP_FUZZ_SECONDS:-60}"
