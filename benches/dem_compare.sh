#!/usr/bin/env bash
# A DEM export against running the code it predicts, side by side: criterion's time of
# granulab's export and of one impact on each code's force law, then hyperfine's time of
# each code running the exported check input (γ-Al₂O₃, 1 m/s, t_c/10000 steps).
#     bash benches/dem_compare.sh   (needs lmp, liggghts, yade and hyperfine)
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), rustc $(rustc --version | cut -d' ' -f2)"
cargo bench --bench dem -- --warm-up-time 1 --measurement-time 3 2>&1 | grep -E "^dem-|time:"
cargo build --release -q --bin granulab
DIR="$(mktemp -d)"
PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
target/release/granulab --addr "127.0.0.1:$PORT" >"$DIR/server.log" 2>&1 &
SERVER=$!
trap 'kill $SERVER 2>/dev/null || true; rm -rf "$DIR"' EXIT
for _ in $(seq 50); do curl -sf "http://127.0.0.1:$PORT/healthz" >/dev/null && break; sleep 0.1; done
for cm in "lammps hertz_tsuji" "liggghts thornton_ning" "yade viscoelastic"; do
  set -- $cm
  curl -sf "http://127.0.0.1:$PORT/api/v1/dem-export" -H 'content-type: application/json' \
    -d "{\"material\": \"gamma_alumina\", \"code\": \"$1\", \"model\": \"$2\", \"velocities_m_per_s\": [1, 2, 3, 4, 5]}" |
    python3 -c 'import json, sys; d = json.load(sys.stdin); open(sys.argv[1], "w").write(d["input"]); print(d["check"]["command"])' "$DIR/$1-$2" >/dev/null
done
cd "$DIR"
hyperfine -N --warmup 1 --runs 10 \
  'lmp -in lammps-hertz_tsuji -log none -nocite -screen none' \
  'liggghts -in liggghts-thornton_ning -log none -screen none' \
  'yade -n -x yade-viscoelastic' 2>&1 | grep -E "Benchmark|Time"
