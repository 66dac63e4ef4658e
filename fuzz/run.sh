#!/usr/bin/env bash
# fuzz/run.sh SECONDS: builds fuzz_model_loader with clang (build/fuzz), seeds a
# corpus from the real models (../shared/models, SODA_SHARED_MODELS) and the
# project's models, and fuzzes for SECONDS seconds. Exits non-zero when the
# fuzzer finds a crash, a trapped invariant, a leak or a timeout; the input is
# left in build/fuzz/artifacts/.
#
# Everything it writes stays under the build folder: seeds are copied there,
# never into the source tree. The corpus in build/fuzz/corpus grows across runs.
set -euo pipefail

if [[ $# -ne 1 || ! $1 =~ ^[0-9]+$ ]]; then
  echo "usage: $0 SECONDS" >&2
  exit 2
fi
seconds=$1
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SODA_FUZZ_BUILD:-$root/build/fuzz}
shared=${SODA_SHARED_MODELS:-$root/../shared/models}
max_len=${SODA_FUZZ_MAX_LEN:-262144}  # above car.xml (211 KiB), the largest real model

# Debian ships clang-14 both as clang++ and clang++-14; take whichever exists.
pick() { for c in "$@"; do command -v "$c" >/dev/null 2>&1 && { echo "$c"; return; }; done; echo "$1"; }
export CC=${CC:-$(pick clang clang-14)}
export CXX=${CXX:-$(pick clang++ clang++-14)}

cmake -S "$root" -B "$build" -G Ninja -DSODA_BUILD_FUZZ=ON -DSODA_BUILD_TESTS=OFF \
  -DSODA_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target fuzz_model_loader

corpus=$build/corpus
seeds=$build/seeds
artifacts=$build/artifacts
rm -rf "$seeds"
mkdir -p "$corpus" "$seeds" "$artifacts"
shopt -s nullglob
n=0
for f in "$shared"/*.xml "$shared"/invalid/* "$root"/models/*.xml; do
  [[ -f $f ]] || continue
  # The folder name keeps same-named files from the two model folders apart.
  cp "$f" "$seeds/$(basename "$(dirname "$f")")-$(basename "$f")"
  n=$((n + 1))
done
echo "seeded $n files into $seeds"

log=$build/fuzz-$(date +%Y%m%d-%H%M%S).log
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
"$build/fuzz/fuzz_model_loader" "$corpus" "$seeds" \
  -max_total_time="$seconds" -max_len="$max_len" -timeout=30 \
  -dict="$root/fuzz/model.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
  2>&1 | tee "$log" || status=$?

echo "log: $log"
if [[ $status -ne 0 ]]; then
  echo "fuzz_model_loader failed (exit $status); inputs in $artifacts:" >&2
  ls -l "$artifacts" >&2
  exit "$status"
fi
