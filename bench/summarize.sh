#!/usr/bin/env bash
# bench/summarize.sh RESULTS.json: the medians from one soda_bench run made with
# --benchmark_repetitions=N --benchmark_out=RESULTS.json, as a Markdown table,
# then for every bout pair the all-pairs / broad-phase ratio of those medians.
# Both sides of a ratio come from the same invocation, so they share whatever
# load the machine had at the time.
set -euo pipefail
results=${1:?usage: $0 RESULTS.json}
command -v jq >/dev/null || { echo "jq is not installed" >&2; exit 1; }

jq -r '
  def fmt: if . >= 100 then (. | floor | tostring) else ((. * 100 | round) / 100 | tostring) end;
  def rate($what): if . >= 1e6 then "\(. / 1e6 * 100 | round / 100) M \($what)/s"
                   elif . >= 1e3 then "\(. / 1e3 * 10 | round / 10) k \($what)/s"
                   else "\(. | round) \($what)/s" end;
  "| benchmark | median real | median CPU | rate |",
  "|---|---:|---:|---:|",
  (.benchmarks[] | select(.aggregate_name == "median") |
    "| \(.run_name) | \(.real_time | fmt) \(.time_unit) | \(.cpu_time | fmt) \(.time_unit) | " +
    ((."steps/s" // ."frames/s" // .bytes_per_second) as $r
     | if $r == null then "" elif .bytes_per_second then "\($r / 1048576 | round) MiB/s"
       elif ."steps/s" then ($r | rate("steps")) else ($r | rate("frames")) end) + " |"),
  (.benchmarks[] | select(.error_occurred == true) | "| \(.run_name // .name) | skipped: \(.error_message) | | |")
' "$results"

echo
jq -r '
  [.benchmarks[] | select(.aggregate_name == "median") | {key: .run_name, value: .real_time}]
  | from_entries as $t
  | "| pair | broad phase | all pairs | all pairs / broad phase |",
    "|---|---:|---:|---:|",
    ($t | keys[] | select(endswith("/broad_phase")) | rtrimstr("/broad_phase") as $p
     | select($t[$p + "/all_pairs"] != null)
     | "| \($p) | \($t[$p + "/broad_phase"] * 100 | round / 100) ms | \($t[$p + "/all_pairs"] * 100 | round / 100) ms | \($t[$p + "/all_pairs"] / $t[$p + "/broad_phase"] * 100 | round / 100)x |")
' "$results"
