#!/usr/bin/env bash
# The demo: checks the project's own creatures, plays a round robin among six
# of them under the arena rules, and draws one bout. Usage: demo.sh SODASUMO
set -euo pipefail
cd "$(dirname "$0")/.."
sodasumo=${1:-build/release/cli/sodasumo}
mkdir -p out

echo "== The project's creatures (models/)"
"$sodasumo" validate models/*.xml

roster=(bulldozer caterpillar box_trotter jelly_blob hoop_roller pocket_tripod)
echo
echo "== Round robin, arena rules, 60 s, each pairing on both sides"
for l in "${roster[@]}"; do
  for r in "${roster[@]}"; do
    [[ $l == "$r" ]] && continue
    "$sodasumo" bout "models/$l.xml" "models/$r.xml" --ruleset arena
  done
done

echo
echo "== One classic (2008 rules) bout, recorded and drawn"
"$sodasumo" bout models/bulldozer.xml models/caterpillar.xml --replay out/bulldozer-caterpillar.replay
"$sodasumo" replay out/bulldozer-caterpillar.replay --svg out/bulldozer-caterpillar.svg
echo "Open out/bulldozer-caterpillar.svg to see it."
