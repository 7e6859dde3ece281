#!/usr/bin/env bash
# A script a user would write: send a testing machine's CSV export (metadata lines, ';' as
# separator, a decimal comma, a units row in mm and N) of a granule's compression as it is
# to the analysis, and print E1, the yield point and the cycles with their uncertainties.
# The curve here is Hertz (E* = 3.09e10 Pa, d = 1.8 mm) to 3 N after a 5 µm approach.
#     bash examples/compression_analysis.sh [http://127.0.0.1:8080]
set -euo pipefail
BASE="${1:-http://127.0.0.1:8080}"
CSV=$(python3 -c '
import math
c = 3.093e10 * math.sqrt(1.8e-3) / 6
print("Machine: example\nSpecimen: granule 1\nDeformation;Standard force\nmm;N")
for i in range(400):
    s = -5e-6 + 9e-6 * i / 399
    f = c * max(s, 0.0) ** 1.5 + 0.002 * math.sin(7.3 * i)
    print(("%.7f;%.6f" % (s * 1e3, f)).replace(".", ","))
')
curl -sf "$BASE/api/v1/compression/analysis?diameter_m=1.8e-3&poisson_ratio=0.25&plates=rigid" \
  -H 'content-type: text/csv' --data-binary "$CSV" | python3 -c '
import json, sys
r = json.load(sys.stdin)
e = r["youngs_modulus_pa"]
print("E1 = %.4g Pa ± %.2g" % (e["value"], e["uncertainty"]))
c = r["contact_displacement_m"]
print("contact at %.3g m ± %.2g" % (c["value"], c["uncertainty"]))
print("yield force:", r["yield_force_n"], "metadata:", r["input"]["metadata"])
for w in r["warnings"]:
    print("warning:", w)
'
