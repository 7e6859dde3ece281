#!/usr/bin/env bash
# A script a user would write: fit a granule to a cyclic compression test given per cycle
# (Table 6 of the paper: zeolite 13X, d = 1.62 mm, five cycles at each of 2.2 / 5.2 / 8.2 /
# 11.2 N, the first cycle's W_L and W_el), then drop the fitted granule at 1 m/s.
#     bash examples/compression_fit.sh [http://127.0.0.1:8080]
set -euo pipefail
BASE="${1:-http://127.0.0.1:8080}"
FIT=$(curl -sf "$BASE/api/v1/compression/fit" -H 'content-type: application/json' -d '{
  "diameter_m": 1.62e-3, "density_kg_m3": 1150, "family": "power_law_plastic_hertzian",
  "saturation_alpha": 2.0,
  "rows": [
    {"amplitude_n": 2.2, "repeats": 5, "loading_work_j": 14.7e-6, "elastic_work_j": 4.8e-6},
    {"amplitude_n": 5.2, "repeats": 5, "loading_work_j": 49.5e-6, "elastic_work_j": 17.5e-6},
    {"amplitude_n": 8.2, "repeats": 5, "loading_work_j": 80.7e-6, "elastic_work_j": 29.0e-6},
    {"amplitude_n": 11.2, "repeats": 5, "loading_work_j": 123.7e-6, "elastic_work_j": 46.2e-6}]
}')
echo "$FIT" | python3 -c '
import json, sys
r = json.load(sys.stdin)
for p in r["parameters"]:
    print("%-28s %.4g ± %.2g" % (p["name"], p["value"], p["std"]))
for row in r["residuals"]:
    m = row["model"]
    print("%5.1f N: e_eq %.3f  W_L %.1f uJ  W_el %.1f uJ" % (row["amplitude_n"], m["equivalent_restitution"], m["loading_work_j"] * 1e6, m["elastic_work_j"] * 1e6))
print("quality:", r["quality"])
'
LAW=$(echo "$FIT" | python3 -c 'import json, sys; print(json.dumps(json.load(sys.stdin)["law"]))')
curl -sf "$BASE/api/v1/impact" -H 'content-type: application/json' \
  -d "{\"material\": \"zeolite_13x\", \"diameter_m\": 1.62e-3, \"law\": $LAW, \"velocity_m_per_s\": 1.0}" \
  | python3 -c 'import json, sys; r = json.load(sys.stdin); print("impact at 1 m/s:", {k: r[k] for k in r if "restitution" in k})'
# The same granule as a preset (the fit above on Table 6, stored with its source):
curl -sf "$BASE/api/v1/compression" -H 'content-type: application/json' -d '{
  "material": "zeolite_13x_table6", "breakage": {"enabled": false},
  "program": {"steps": [{"type": "load", "until": {"force_n": 2.2}}, {"type": "unload", "until": {"force_n": 0}}]}}' \
  | python3 -c 'import json, sys; c = json.load(sys.stdin)["cycles"][0]; print("preset zeolite_13x_table6 at 2.2 N: e_eq %.3f" % c["equivalent_restitution"])'
