#!/usr/bin/env bash
# Time per Hertz impact (γ-Al2O3, 2 m/s, |Δe| ≤ 1e-8, |Δt_c|/t_c ≤ 1e-8), side by side:
# granulab's DOP853/DOPRI5 and the ode_solvers crate (criterion), then scipy's solve_ivp.
#     bash benches/compare.sh
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), rustc $(rustc --version | cut -d' ' -f2)"
cargo bench --bench impact -- --warm-up-time 2 --measurement-time 5 2>&1 | grep -E "granulab |ode_solvers |time:|^hertz"
cargo bench --bench impact_answer -- --warm-up-time 1 --measurement-time 3 whole_answer/hertz 2>&1 | grep -E "curve points|time:|^whole"
python3 benches/scipy_impact.py 300
