#!/usr/bin/env bash
# Service throughput on loopback with wrk (Debian package): POST /api/v1/impact (default
# Hertz case, 200 curve points) beside GET /healthz, at 1, 16 and 64 connections.
#     bash benches/service.sh [seconds per run, default 10]
set -euo pipefail
secs="${1:-10}"
source "$(dirname "$0")/server.sh"
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); server $addr; wrk 2 threads, ${secs}s per run"
printf "%-8s %-12s %10s %10s %10s %10s %8s\n" route connections rps p50_us p99_us requests errors
for c in 1 16 64; do
  t=$(( c < 2 ? 1 : 2 ))
  for route in healthz impact; do
    if [ "$route" = healthz ]; then url="$addr/healthz"; else url="$addr/api/v1/impact"; fi
    line=$(wrk -t"$t" -c"$c" -d"${secs}s" --latency -s "benches/$route.lua" "$url" | grep RESULT)
    eval "$(echo "$line" | sed 's/RESULT //')"
    printf "%-8s %-12s %10s %10s %10s %10s %8s\n" "$route" "$c" "$rps" "$p50_us" "$p99_us" "$requests" "$errors"
  done
done
# /healthz while heavy computations run: 4 clients keep posting 1.5-million-step RK4
# impacts (about 0.2 s each, on the pool) for the whole run.
heavy='{"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "rk4", "dt_s": 3.6e-12}, "curve_points": 0}'
end=$(( $(date +%s) + secs + 1 ))
for _ in 1 2 3 4; do
  ( while [ "$(date +%s)" -lt "$end" ]; do curl -s -o /dev/null -H 'content-type: application/json' -d "$heavy" "$addr/api/v1/impact"; done ) &
done
sleep 0.5
line=$(wrk -t2 -c16 -d"${secs}s" --latency -s benches/healthz.lua "$addr/healthz" | grep RESULT)
eval "$(echo "$line" | sed 's/RESULT //')"
printf "%-8s %-12s %10s %10s %10s %10s %8s   (while 4 clients post heavy RK4 jobs)\n" healthz 16 "$rps" "$p50_us" "$p99_us" "$requests" "$errors"
wait
