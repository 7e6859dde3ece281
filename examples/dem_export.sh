#!/usr/bin/env bash
# A script a DEM modeller would write: export γ-Al₂O₃'s calibration to LAMMPS (Hertz with
# Tsuji damping) for impacts of 1–5 m/s on the steel plate, print what LAMMPS will
# compute and the mismatch against granulab's law, then run the check input with the
# installed `lmp` at the check velocity and at 3 m/s and compare its printed line.
#     bash examples/dem_export.sh [http://127.0.0.1:8080]
set -euo pipefail
BASE="${1:-http://127.0.0.1:8080}"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
curl -sf "$BASE/api/v1/dem-export" -H 'content-type: application/json' \
  -d '{"material": "gamma_alumina", "code": "lammps", "model": "hertz_tsuji", "velocities_m_per_s": [1, 2, 3, 4, 5]}' \
  > "$DIR/export.json"
python3 - "$DIR" <<'PY'
import json, sys
d = json.load(open(sys.argv[1] + "/export.json"))
open(sys.argv[1] + "/" + d["check"]["file_name"], "w").write(d["input"])
print(d["code_version"], "—", d["model"])
for p in d["parameters"]:
    print("  %-6s = %.6g %s" % (p["name"], p["value"], p["unit"]))
print("  timestep_s = %.3g (stable up to %.3g)" % (d["timestep_s"], d["timestep"]["critical_timestep_s"]))
print("  v, m/s   e granulab   e LAMMPS   t_c granulab, µs   t_c LAMMPS, µs")
for m in d["mismatch"]:
    print("  %-8g %-12.4f %-10.4f %-18.3f %.3f" % (m["velocity_m_per_s"], m["granulab"]["restitution"],
          m["code"]["restitution"], 1e6 * m["granulab"]["contact_time_s"], 1e6 * m["code"]["contact_time_s"]))
for w in d["warnings"]:
    print("  warning:", w[:160] + ("…" if len(w) > 160 else ""))
PY
cd "$DIR"
for v in 1 3; do
  line=$(lmp -in in.granulab_check -log none -nocite -var v "$v" | grep '^granulab_check')
  python3 - "$line" "$v" <<'PY'
import json, sys
line, v = sys.argv[1], float(sys.argv[2])
got = dict(w.split("=") for w in line.split()[1:])
d = json.load(open("export.json"))
p = next(p for p in d["predicted"] if p["velocity_m_per_s"] == v)
de = float(got["e"]) / p["restitution"] - 1
dt = float(got["tc"]) / p["contact_time_s"] - 1
print("  lmp at %g m/s: %s  (predicted e %.6f, t_c %.6e: %+.1e, %+.1e)" % (v, line, p["restitution"], p["contact_time_s"], de, dt))
assert abs(de) < 1e-3 and abs(dt) < 1e-3
PY
done
