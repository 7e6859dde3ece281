#!/usr/bin/env bash
# Instructions per impact of `auto` without and with the 200-point curve, for every
# rate-independent law of benches/impact_answer.rs, counted by callgrind (the load of a
# shared machine does not change them; the two runs' difference over 1000 impacts, so the
# one-off costs cancel):
#     bash benches/instructions.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=$(cargo bench --bench bench_loop --no-run --message-format=json 2>/dev/null \
  | python3 -c 'import json, sys; print([j["executable"] for j in map(json.loads, sys.stdin) if j.get("executable")][-1])')
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$BIN" "$1" auto "$2" "$3" 2>&1 | sed -n 's/.*refs: *//p' | tr -d ,; }
printf "%-27s %12s %12s %6s\n" law "no curve" "200 points" ratio
for law in hertz elastic_plastic plastic elastic_perfectly_plastic walton_braun thornton; do
  per() { echo $(( ($(count 2000 "$1" $law) - $(count 1000 "$1" $law)) / 1000 )); }
  a=$(per 0); b=$(per 200)
  printf "%-27s %12d %12d %6.2f\n" $law "$a" "$b" "$(echo "$b / $a" | bc -l)"
done
