#!/usr/bin/env bash
# Load shedding on loopback with wrk (Debian package), side by side in one run:
#   1. GET /healthz alone (16 connections);
#   2. GET /healthz while 32 connections keep posting heavy sweeps (benches/heavy.lua,
#      about 0.6 s of computing each; the pool has two slots per core, so most are shed);
#   3. the heavy posts themselves (wrk: every answer, mostly 503);
#   4. one heavy request at a time under that load, by curl: the refusals' latency, their
#      Retry-After, and how many were served instead.
#     bash benches/shed.sh [seconds per run, default 10]
set -euo pipefail
secs="${1:-10}"
source "$(dirname "$0")/server.sh"
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); server $addr; ${secs}s per run"
row() { eval "$(echo "$2" | sed 's/RESULT //')"; printf "%-44s %10s %10s %10s %10s %s\n" "$1" "$rps" "$p50_us" "$p99_us" "$requests" "${3:-}"; }
printf "%-44s %10s %10s %10s %10s %s\n" case rps p50_us p99_us requests note
row "healthz, 16 conns, no load" "$(wrk -t2 -c16 -d"${secs}s" --latency -s benches/healthz.lua "$addr/healthz" | grep RESULT)"
heavy=$(mktemp)
wrk -t1 -c32 -d"$((secs + 2))s" --latency -s benches/heavy.lua "$addr/api/v1/work-precision" > "$heavy" &
wpid=$!
sleep 1
body=$(sed -n "s/^wrk.body = '\(.*\)'$/\1/p" benches/heavy.lua)
probe=$(mktemp)
( end=$(( $(date +%s) + secs )); while [ "$(date +%s)" -lt "$end" ]; do
    curl -s -o /dev/null -D - -w 'CODE %{http_code} %{time_total}\n' -H 'content-type: application/json' -d "$body" "$addr/api/v1/work-precision" \
      | tr -d '\r' | awk '/^retry-after:/ {r=$2} /^CODE/ {print $2, $3, (r ? r : "-")}'
    sleep 0.2
  done ) > "$probe" &
ppid=$!
row "healthz, 16 conns, 32 posting heavy sweeps" "$(wrk -t1 -c16 -d"${secs}s" --latency -s benches/healthz.lua "$addr/healthz" | grep RESULT)"
wait $ppid $wpid
line=$(grep RESULT "$heavy")
row "heavy sweeps, 32 conns (all answers)" "$line" "non-2xx=$(echo "$line" | sed 's/.*non2xx=//')"
# the probe: refusals (503) and served (200), latencies in µs
served=$(awk '$1 == 200' "$probe" | wc -l)
retry=$(awk '$1 == 503 {print $3}' "$probe" | sort -n | uniq -c | awk '{printf " %s s ×%s", $2, $1}')
awk '$1 == 503 {printf "%d\n", $2 * 1e6}' "$probe" | sort -n | awk -v served="$served" -v retry="$retry" '
  {t[NR] = $1}
  END {
    name = "heavy probe, 1 at a time (refusals)"
    if (NR == 0) { printf "%-44s no refusal; %d served\n", name, served; exit }
    p99 = t[NR < 100 ? NR : int(0.99 * NR)]
    printf "%-44s %10s %10d %10d %10d served=%d, Retry-After:%s\n", name, "-", t[int((NR + 1) / 2)], p99, NR, served, retry
  }'
