#!/usr/bin/env bash
# fuzz/run.sh SECONDS [HTTP_SECONDS]: builds both libFuzzer targets with clang
# (build/fuzz) and runs each in turn: fuzz_model_loader for SECONDS, seeded from
# the real models (../shared/models, SODA_SHARED_MODELS) and the project's;
# then fuzz_http_handler for HTTP_SECONDS (default SECONDS), seeded from
# fuzz/http_seeds. A 0 skips that target. Exits non-zero when a fuzzer finds a
# crash, a trapped invariant, a leak or a timeout; the input is left in
# build/fuzz/artifacts/<target>/.
#
# Everything it writes stays under the build folder: seeds are copied there,
# never into the source tree. The corpora in build/fuzz/corpus/<target> grow
# across runs.
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 || ! $1 =~ ^[0-9]+$ || ! ${2:-0} =~ ^[0-9]+$ ]]; then
  echo "usage: $0 SECONDS [HTTP_SECONDS]" >&2
  exit 2
fi
seconds=$1
http_seconds=${2:-$1}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SODA_FUZZ_BUILD:-$root/build/fuzz}
shared=${SODA_SHARED_MODELS:-$root/../shared/models}
max_len=${SODA_FUZZ_MAX_LEN:-262144}  # above car.xml (211 KiB), the largest real model

# Debian ships clang-14 both as clang++ and clang++-14; take whichever exists.
pick() { for c in "$@"; do command -v "$c" >/dev/null 2>&1 && { echo "$c"; return; }; done; echo "$1"; }
export CC=${CC:-$(pick clang clang-14)}
export CXX=${CXX:-$(pick clang++ clang++-14)}

targets=()
[[ $seconds -gt 0 ]] && targets+=(fuzz_model_loader)
[[ $http_seconds -gt 0 ]] && targets+=(fuzz_http_handler)
[[ ${#targets[@]} -gt 0 ]] || exit 0

launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -O1 and line tables only, as OSS-Fuzz builds: a fuzzer needs its coverage and
# a symbolised stack trace, not full debug info, and this build compiles the
# engine and the server again under ASan + UBSan (README, Tests, has the cost).
# No Python module: the build makes only the two fuzz targets.
cmake -S "$root" -B "$build" -G Ninja -DSODA_BUILD_FUZZ=ON -DSODA_BUILD_TESTS=OFF \
  -DSODA_BUILD_BENCH=OFF -DSODA_BUILD_PYTHON=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_UNITY_BUILD=ON \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" "${launcher[@]}" >/dev/null
start=$(date +%s)
cmake --build "$build" --target "${targets[@]}"
echo "built ${targets[*]} in $(( $(date +%s) - start )) s"

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
shopt -s nullglob

# run TARGET SECONDS SEEDS DICT EXTRA_ARGS...
run() {
  local target=$1 secs=$2 seeds=$3 dict=$4
  shift 4
  local corpus=$build/corpus/$target artifacts=$build/artifacts/$target
  mkdir -p "$corpus" "$artifacts"
  local log=$build/$target-$(date +%Y%m%d-%H%M%S).log status=0
  "$build/fuzz/$target" "$corpus" "$seeds" -max_total_time="$secs" -timeout=30 \
    -dict="$dict" -artifact_prefix="$artifacts/" -print_final_stats=1 "$@" \
    2>&1 | tee "$log" || status=$?
  echo "log: $log"
  if [[ $status -ne 0 ]]; then
    echo "$target failed (exit $status); inputs in $artifacts:" >&2
    ls -l "$artifacts" >&2
    exit "$status"
  fi
}

if [[ $seconds -gt 0 ]]; then
  seeds=$build/seeds/fuzz_model_loader
  rm -rf "$seeds"
  mkdir -p "$seeds"
  n=0
  for f in "$shared"/*.xml "$shared"/invalid/* "$root"/models/*.xml; do
    [[ -f $f ]] || continue
    # The folder name keeps same-named files from the two model folders apart.
    cp "$f" "$seeds/$(basename "$(dirname "$f")")-$(basename "$f")"
    n=$((n + 1))
  done
  echo "seeded $n files into $seeds"
  run fuzz_model_loader "$seconds" "$seeds" "$root/fuzz/model.dict" -max_len="$max_len"
fi

if [[ $http_seconds -gt 0 ]]; then
  seeds=$build/seeds/fuzz_http_handler
  rm -rf "$seeds"
  mkdir -p "$seeds"
  cp "$root"/fuzz/http_seeds/*.http "$seeds/"
  # Requests are short; a model upload (the largest seed) is about 2 KiB.
  run fuzz_http_handler "$http_seconds" "$seeds" "$root/fuzz/http.dict" -max_len=16384
fi
