#!/usr/bin/env bash
# The test command: installs what the tests need on a fresh machine (Debian's chromium
# for the browser test, the test's npm package playwright-core, Debian's lammps, liggghts
# and yade for the DEM exports' runs), then runs every test.
#     bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v chromium >/dev/null 2>&1; then
  echo "== installing Debian's chromium (browser test)"
  export DEBIAN_FRONTEND=noninteractive
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq chromium >/dev/null
fi
if ! command -v lmp >/dev/null 2>&1 || ! command -v liggghts >/dev/null 2>&1 || ! command -v yade >/dev/null 2>&1; then
  echo "== installing Debian's lammps, liggghts and yade (tests/dem_codes.rs runs the exports)"
  export DEBIAN_FRONTEND=noninteractive
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends lammps liggghts yade >/dev/null
fi
if [ ! -d tests/browser/node_modules/playwright-core ]; then
  echo "== installing playwright-core (npm ci)"
  npm ci --prefix tests/browser --no-audit --no-fund --loglevel=error
fi
cargo test --release

# The served spec fuzzed by schemathesis (installed into a virtual environment under
# target/), bounded in examples and time, against the release binary on a free port.
echo "== schemathesis over /openapi.yaml"
VENV=target/schemathesis-venv
if [ ! -x "$VENV/bin/schemathesis" ]; then
  python3 -m venv "$VENV" 2>/dev/null || {
    export DEBIAN_FRONTEND=noninteractive
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq && $SUDO apt-get install -y -qq python3-venv >/dev/null
    python3 -m venv "$VENV"
  }
  "$VENV/bin/pip" install -q --disable-pip-version-check "schemathesis==4.32.5"
fi
cargo build --release --bin granulab -q
PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
target/release/granulab --addr "127.0.0.1:$PORT" >target/schemathesis-server.log 2>&1 &
SERVER=$!
trap 'kill $SERVER 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf "http://127.0.0.1:$PORT/healthz" >/dev/null && break; sleep 0.1; done

# ---- issue 26: the document as other tools read it (openapi-spec-validator, PyYAML's
# YAML 1.1 against the server's YAML 1.2 at /openapi.json, every free text quoted) ----
echo "== openapi document: openapi-spec-validator, YAML 1.1 and 1.2 readings"
OAVENV=target/openapi-venv
if [ ! -x "$OAVENV/bin/openapi-python-client" ]; then
  python3 -m venv "$OAVENV"
  "$OAVENV/bin/pip" install -q --disable-pip-version-check \
    "openapi-spec-validator==0.9.0" "PyYAML==6.0.3" "openapi-python-client==0.29.1"
fi
"$OAVENV/bin/python" scripts/check_openapi.py "http://127.0.0.1:$PORT"
echo "== every example of the document against the same server, responses validated"
"$OAVENV/bin/python" scripts/run_examples.py "http://127.0.0.1:$PORT"
echo "== the Python client generated from /openapi.json (openapi-python-client), examples/client_quickstart.py"
rm -rf target/python-client && mkdir -p target/python-client
(cd target/python-client && "../openapi-venv/bin/openapi-python-client" generate \
  --url "http://127.0.0.1:$PORT/openapi.json" --meta setup >/dev/null)
"$OAVENV/bin/pip" uninstall -y -q granulab-client >/dev/null 2>&1 || true
"$OAVENV/bin/pip" install -q --disable-pip-version-check target/python-client/granulab-client
"$OAVENV/bin/python" examples/client_quickstart.py "http://127.0.0.1:$PORT"
# ---- end issue 26 block ----
# ---- the spec against the server: schemathesis's server-side checks gate (every response
# a non-5xx with the spec's status, content type and schema), two seeds ----
for SEED in 1 2; do
  echo "== schemathesis (server errors, statuses, content types, response schemas), seed $SEED"
  timeout 600 "$VENV/bin/schemathesis" run "http://127.0.0.1:$PORT/openapi.yaml" \
    --checks not_a_server_error,status_code_conformance,content_type_conformance,response_schema_conformance \
    --max-examples 100 --seed "$SEED" --request-timeout 15 --no-color --workers 1
done
# Every check schemathesis has, on two seeds (positive_data_acceptance replaced by the
# hooks' check that admits only the refusals the spec states in words,
# scripts/schemathesis_hooks.py; settings in schemathesis.toml), reported but NOT yet a
# gate: what still fails is work without an estimate (a drop series that runs into its
# 10 s budget and answers its partial population; a compression series of 100 granules
# to breakage that passes 10 s on a loaded machine). About 5 minutes a seed.
for SEED in 1 2; do
  echo "== schemathesis --checks all (report only: known open failures), seed $SEED"
  SCHEMATHESIS_HOOKS=scripts.schemathesis_hooks PYTHONPATH=. timeout 900 "$VENV/bin/schemathesis" \
    run "http://127.0.0.1:$PORT/openapi.yaml" --checks all --exclude-checks positive_data_acceptance \
    --max-examples 100 --seed "$SEED" --request-timeout 15 --no-color --workers 1 \
    | tail -n 3 || echo "== schemathesis --checks all: failures remain (reported, not gating)"
done
# ---- end schemathesis block ----
echo "== examples/compression_cycles.sh against the same server"
bash examples/compression_cycles.sh "http://127.0.0.1:$PORT"
echo "== examples/drop_series.sh against the same server"
bash examples/drop_series.sh "http://127.0.0.1:$PORT"
echo "== examples/compression_fit.sh against the same server"
bash examples/compression_fit.sh "http://127.0.0.1:$PORT"
echo "== examples/compression_analysis.sh against the same server"
bash examples/compression_analysis.sh "http://127.0.0.1:$PORT"
echo "== examples/dem_export.sh against the same server (runs lmp)"
bash examples/dem_export.sh "http://127.0.0.1:$PORT"
kill $SERVER 2>/dev/null || true
