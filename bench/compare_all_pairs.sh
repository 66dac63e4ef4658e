#!/usr/bin/env bash
# bench/compare_all_pairs.sh BASELINE_CLI NEW_CLI [RULESET]: plays every ordered
# pair of the real models (as saved, and with the right one inverted) through
# both binaries and compares the JSON byte for byte. A speed change to the
# engine must leave every bout identical, so any difference fails the script.
#
# Models come from SODA_SHARED_MODELS (default ../shared/models; every *.xml
# in it, so 14 models give 196 pairs and 392 bouts). RULESET defaults to
# classic. Exit status 0 only when all bouts match.
#
# SODA_NEW_KERNELS=baseline runs NEW_CLI with SODASUMO_VECTOR_KERNELS=baseline
# (SSE2 only; docs/cli.md): with the same binary on both sides, that checks
# the path of CPUs without AVX-512F against this machine's on every pair.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
baseline=${1:?usage: compare_all_pairs.sh BASELINE_CLI NEW_CLI [RULESET]}
new=${2:?usage: compare_all_pairs.sh BASELINE_CLI NEW_CLI [RULESET]}
rules=${3:-classic}
new_kernels=${SODA_NEW_KERNELS:-widest}
shared=${SODA_SHARED_MODELS:-$root/../shared/models}

models=("$shared"/*.xml)
bouts=0
differ=0
for a in "${models[@]}"; do
  for b in "${models[@]}"; do
    for right in as-saved inverted; do
      args=(bout "$a" "$b" --ruleset "$rules" --left as-saved --right "$right" --json)
      # A bout that fails must fail the same way in both: compare status too.
      old_out=$(SODASUMO_VECTOR_KERNELS=widest "$baseline" "${args[@]}" 2>&1; echo "status $?")
      new_out=$(SODASUMO_VECTOR_KERNELS=$new_kernels "$new" "${args[@]}" 2>&1; echo "status $?")
      bouts=$((bouts + 1))
      if [[ $old_out != "$new_out" ]]; then
        differ=$((differ + 1))
        echo "DIFFERS: $(basename "$a") vs $(basename "$b") --right $right" >&2
        diff <(echo "$old_out") <(echo "$new_out") >&2 || true
      fi
    done
  done
done
echo "$rules ($new_kernels kernels on the new side): $bouts bouts, $differ differ"
[[ $differ -eq 0 ]]
