#!/usr/bin/env bash
# The test command: installs what the tests need on a fresh machine (Debian's chromium
# for the browser test, the test's npm package playwright-core), then runs every test.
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
if [ ! -d tests/browser/node_modules/playwright-core ]; then
  echo "== installing playwright-core (npm ci)"
  npm ci --prefix tests/browser --no-audit --no-fund --loglevel=error
fi
cargo test --release
