#!/usr/bin/env bash
# Time per Hertz impact (γ-Al2O3, 2 m/s, |Δe| ≤ 1e-8, |Δt_c|/t_c ≤ 1e-8), side by side:
# granulab's DOP853/DOPRI5 and the ode_solvers crate (criterion), the whole answer of
# `auto` without and with the 200-point curve for every rate-independent law (criterion),
# then scipy's solve_ivp without and with the same curve (dense output). The load average
# is printed before each part: the machine may be shared.
#     bash benches/compare.sh
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), rustc $(rustc --version | cut -d' ' -f2)"
echo "== load average: $(cut -d' ' -f1-3 /proc/loadavg)"
cargo bench --bench impact -- --warm-up-time 2 --measurement-time 5 2>&1 | grep -E "granulab |ode_solvers |time:|^hertz"
echo "== load average: $(cut -d' ' -f1-3 /proc/loadavg)"
cargo bench --bench impact_answer -- --warm-up-time 1 --measurement-time 3 whole_answer 2>&1 | grep -E "curve points|time:|^whole"
echo "== load average: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 benches/scipy_impact.py 300
echo "== load average: $(cut -d' ' -f1-3 /proc/loadavg)"
