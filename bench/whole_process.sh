#!/usr/bin/env bash
# bench/whole_process.sh [BUILD_DIR]: wall-clock time of whole `sodasumo bout`
# processes (start-up, loading two files, one 3001-frame classic bout with no
# flips, JSON out), timed with hyperfine, against the 2008 Java engine's
# per-process figures for the same three pairs. The target is 50x.
#
# BUILD_DIR defaults to build/bench (a Release build; see docs/benchmarks.md).
# Models come from SODA_SHARED_MODELS, default ../shared/models. hyperfine's
# JSON exports and the CLI's own output land in BUILD_DIR/whole_process/.
# SODA_BENCH_RUNS sets the minimum number of timed runs (default 20).
# SODA_BASELINE_CLI, if set, is another sodasumo (say, a build of the tree
# before a change) timed in the same hyperfine invocation as this one, pair by
# pair, so that both see the same load on a shared machine: compare the two
# medians of one invocation, not figures from different times. The start-up
# floor (`sodasumo --version`, and the baseline's) is timed first, the same way,
# with the machine's own floor: an empty static process, and one that faults in
# 200 fresh pages (bench/process/touch_pages.c, built here with cc -static), so
# that the table can say when a budget is below what any process costs here.
# With /usr/bin/time present, each bout's page faults are counted too.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/bench}
cli=$build/cli/sodasumo
shared=${SODA_SHARED_MODELS:-$root/../shared/models}
runs=${SODA_BENCH_RUNS:-20}
out=$build/whole_process
target_ratio=50

for tool in hyperfine jq cc; do
  command -v "$tool" >/dev/null || { echo "$tool is not installed" >&2; exit 1; }
done
if [[ ! -x $cli ]]; then
  echo "no CLI at $cli; build it first: cmake --build $build" >&2
  exit 1
fi
baseline=${SODA_BASELINE_CLI:-}
if [[ -n $baseline && ! -x $baseline ]]; then
  echo "SODA_BASELINE_CLI=$baseline is not executable" >&2
  exit 1
fi
mkdir -p "$out"
touch_pages=$out/touch_pages
cc -O2 -static -o "$touch_pages" "$root/bench/process/touch_pages.c"
fault_pages=200

# -N: no intermediate shell, so the figure is the process and nothing else.
floor=(--command-name "empty static process" "$touch_pages"
  --command-name "static process, $fault_pages page faults" "$touch_pages $fault_pages"
  --command-name "sodasumo --version" "$cli --version")
[[ -n $baseline ]] && floor+=(--command-name "baseline --version" "$baseline --version")
hyperfine -N --warmup 3 --min-runs "$runs" --export-json "$out/start-up.hyperfine.json" "${floor[@]}"
median_of() { jq -r ".results[$1].median" "$out/start-up.hyperfine.json"; }
empty_s=$(median_of 0)
faulting_s=$(median_of 1)

# Minor page faults of one run, when GNU time is there to count them.
faults_of() {
  if [[ -x /usr/bin/time ]]; then
    /usr/bin/time -f %R "$@" 2>&1 >/dev/null | tail -1
  else
    echo "-"
  fi
}

# left right java_ms: the 2008 engine, one process per bout, no flips.
pairs=(
  "daintywalker carefulslug 66"
  "climber monster_truck 414"
  "car treader 2817"
)

rows=()
for p in "${pairs[@]}"; do
  read -r a b java_ms <<<"$p"
  left=$shared/$a.xml
  right=$shared/$b.xml
  for f in "$left" "$right"; do
    [[ -f $f ]] || { echo "missing $f (set SODA_SHARED_MODELS)" >&2; exit 1; }
  done
  name=$a-$b
  # One untimed run first: a CLI that fails or prints no result must not be timed.
  "$cli" bout "$left" "$right" --left as-saved --right as-saved --json >"$out/$name.bout.json"
  jq -e '.frames == 3001' "$out/$name.bout.json" >/dev/null ||
    { echo "$name: the CLI did not report a 3001-frame bout" >&2; exit 1; }
  args=(--command-name "$name" "$cli bout $left $right --left as-saved --right as-saved --json")
  [[ -n $baseline ]] &&
    args+=(--command-name "$name (baseline)" "$baseline bout $left $right --left as-saved --right as-saved --json")
  hyperfine -N --warmup 3 --min-runs "$runs" --export-json "$out/$name.hyperfine.json" "${args[@]}"
  faults=$(faults_of "$cli" bout "$left" "$right" --left as-saved --right as-saved --json)
  rows+=("$name $java_ms $faults $(jq -r '.results[0] | "\(.median) \(.mean) \(.stddev) \(.min) \(.max) \(.times | length)"' \
    "$out/$name.hyperfine.json")")
  if [[ -n $baseline ]]; then
    faults=$(faults_of "$baseline" bout "$left" "$right" --left as-saved --right as-saved --json)
    rows+=("$name(baseline) $java_ms $faults $(jq -r '.results[1] | "\(.median) \(.mean) \(.stddev) \(.min) \(.max) \(.times | length)"' \
      "$out/$name.hyperfine.json")")
  fi
done

echo
awk -v e="$empty_s" -v f="$faulting_s" -v n="$fault_pages" 'BEGIN {
  printf "floor here: an empty static process %.2f ms; a page fault %.1f us (%d pages: %.2f ms)\n",
         e * 1000, (f - e) * 1e6 / n, n, f * 1000
}'
printf '%-36s %10s %10s %10s %6s %7s %10s %9s %10s  %s\n' pair median_ms mean_ms stddev_ms runs faults java_ms speedup \
  budget_ms "target ${target_ratio}x"
for r in "${rows[@]}"; do
  read -r name java_ms faults median mean stddev _min _max n <<<"$r"
  awk -v name="$name" -v java="$java_ms" -v faults="$faults" -v med="$median" -v mean="$mean" -v sd="$stddev" \
    -v n="$n" -v target="$target_ratio" -v empty="$empty_s" 'BEGIN {
      ratio = java / (med * 1000)
      budget = java / target
      verdict = ratio >= target ? "met" : "missed"
      if (ratio < target && budget < empty * 1000) verdict = "missed; the budget is below an empty process"
      printf "%-36s %10.2f %10.2f %10.2f %6d %7s %10d %8.1fx %10.2f  %s\n", name, med * 1000, mean * 1000,
             sd * 1000, n, faults, java, ratio, budget, verdict
    }'
done
