#!/usr/bin/env bash
# A script a user would write: a 20-cycle compression test of a zeolite 13X granule
# (d = 1.68 mm, 7 N amplitude, the paper's Fig. 27–28) on a running granulab server, and
# e_eq (Eq. 61) of every cycle.
#     bash examples/compression_cycles.sh [http://127.0.0.1:8080]
set -euo pipefail
BASE="${1:-http://127.0.0.1:8080}"
curl -sf "$BASE/api/v1/compression" -H 'content-type: application/json' -d '{
  "material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false},
  "program": {"steps": [{"type": "cycle", "count": 20, "steps": [
    {"type": "load", "speed_m_per_s": 2e-5, "until": {"force_n": 7}},
    {"type": "unload", "speed_m_per_s": 2e-5, "until": {"force_n": 0}}]}]}
}' | python3 -c '
import json, sys
r = json.load(sys.stdin)
print("end:", r["end_reason"], "-", r["end_detail"])
for c in r["cycles"]:
    print("cycle %2d: e_eq = %.4f, W_L = %.3f uJ, plastic displacement %.3f um"
          % (c["index"], c["equivalent_restitution"], c["loading_work_j"] * 1e6, c["plastic_displacement_m"] * 1e6))
assert len(r["cycles"]) == 20, "20 cycles"
'
