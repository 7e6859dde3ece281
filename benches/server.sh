# Sourced by benches/service.sh and benches/shed.sh: installs wrk if missing, builds the
# release binary, starts it on a free loopback port and sets $addr (http://127.0.0.1:PORT)
# and $pid; the server is stopped (SIGTERM) when the calling script exits.
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v wrk >/dev/null || { apt-get update -qq && apt-get install -y -qq wrk >/dev/null; }
cargo build --release -q
log=$(mktemp)
./target/release/granulab --addr 127.0.0.1:0 > "$log" 2>&1 &
pid=$!
trap 'kill -TERM $pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do grep -q "listening on" "$log" && break; sleep 0.1; done
addr=$(grep -o 'http://127.0.0.1:[0-9]*' "$log" | head -1)
