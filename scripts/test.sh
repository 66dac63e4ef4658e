#!/usr/bin/env bash
# Sets up and runs every test: the CI build (warnings are errors) with its
# tests, the same tests under ASan+UBSan, and a short fuzzing run of the model
# loader. This is what .ci/run calls. FUZZ_SECONDS (default 30) sets the last.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh --test

cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci

cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan

bash fuzz/run.sh "${FUZZ_SECONDS:-30}"
