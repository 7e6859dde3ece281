#!/usr/bin/env bash
# A script a user would write: a series of drops for each preset on a running granulab
# server (50 valid rebounds from 0.3 m, measured by the camera as in the lab), printing
# mean ± std of e_n beside the paper's Table 7 and the valid fraction beside §3.2's.
#     bash examples/drop_series.sh [http://127.0.0.1:8080]
set -euo pipefail
BASE="${1:-http://127.0.0.1:8080}"
printf '%-24s %-18s %-14s %-8s %s\n' "granule" "e_n (camera)" "Table 7" "valid" "paper"
for id in gamma_alumina zeolite_4a zeolite_13x sodium_benzoate_coarse; do
  curl -sf "$BASE/api/v1/drop/series" -H 'content-type: application/json' \
    -d "{\"material\": \"$id\", \"height_m\": 0.3, \"valid_drops\": 50}" | python3 -c '
import json, sys
r = json.load(sys.stdin)
e, p = r["restitution_normal"], r["paper"]
print("%-24s %.4f ± %.4f    %.3f ± %.3f  %3.0f %%    %3.0f %%" % (
    sys.argv[1], e["mean"], e["std"], p["restitution_normal"]["mean"], p["restitution_normal"]["std"],
    100 * r["valid_fraction"], 100 * p["valid_fraction"]))
assert r["end_reason"] == "complete" and e["n"] == 50, r["end_detail"]
assert abs(e["mean"] - p["restitution_normal"]["mean"]) < 0.01, "e_n against Table 7"
' "$id"
done
