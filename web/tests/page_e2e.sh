#!/bin/sh
# Runs page.e2e.mjs against `swiftlet sim` + `swiftlet gcs` on loopback.
# usage: page_e2e.sh SWIFTLET WEB_TESTS_DIR ARTIFACT_DIR
set -u
bin=$1; tests=$2; artifacts=$3
[ -x /usr/bin/chromium ] || { echo "FAIL: /usr/bin/chromium missing (scripts/install-deps.sh installs it)"; exit 1; }
[ -d "$tests/node_modules/playwright-core" ] || { echo "FAIL: playwright-core missing (scripts/install-deps.sh runs npm ci)"; exit 1; }
dir=$(mktemp -d)
port=$(( 20000 + $$ % 20000 ))
vport=$(( port + 1 )); hport=$(( port + 2 ))
trap 'kill $sim $gcs 2>/dev/null; rm -rf "$dir"' EXIT
"$bin" sim --address "127.0.0.1:$port" --key "$dir/key" --video-to "127.0.0.1:$vport" --duration 60 \
  > /dev/null 2> "$dir/sim.err" &
sim=$!
for i in 1 2 3 4 5 6 7 8 9 10; do [ -f "$dir/key" ] && break; sleep 0.2; done
"$bin" gcs --drone "127.0.0.1:$port" --video "127.0.0.1:$vport" --http "127.0.0.1:$hport" --key "$dir/key" \
  --seconds 60 2> "$dir/gcs.err" &
gcs=$!
sleep 1
node "$tests/page.e2e.mjs" "http://127.0.0.1:$hport/" "$artifacts"
