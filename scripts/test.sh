#!/usr/bin/env bash
# Sets up and runs every test: the CI build (warnings are errors) with its
# tests, the web client's tests in headless Chromium against that build's
# server, the same C++ tests under ASan+UBSan (clang), and short fuzzing runs of
# the model loader and of the server's request handling, built in that same
# sanitized build. This is what .ci/run
# calls. FUZZ_SECONDS (default 30) and HTTP_FUZZ_SECONDS (default 60) set the last.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh --test

cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci

bash web/test/run.sh build/ci/server/sodasumo-server

cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan

SODA_FUZZ_BUILD=$PWD/build/asan bash fuzz/run.sh "${FUZZ_SECONDS:-30}" "${HTTP_FUZZ_SECONDS:-60}"
