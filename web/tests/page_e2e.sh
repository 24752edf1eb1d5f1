#!/bin/sh
# Runs page.e2e.mjs against `swiftlet sim` + `swiftlet gcs` on loopback.
# usage: page_e2e.sh SWIFTLET WEB_TESTS_DIR ARTIFACT_DIR
set -u
bin=$1; tests=$2; artifacts=$3
[ -x /usr/bin/chromium ] || { echo "FAIL: /usr/bin/chromium missing (scripts/install-deps.sh installs it)"; exit 1; }
[ -d "$tests/node_modules/playwright-core" ] || { echo "FAIL: playwright-core missing (scripts/install-deps.sh runs npm ci)"; exit 1; }
dir=$(mktemp -d); sim=""; gcs=""
trap 'kill $sim $gcs 2>/dev/null; rm -rf "$dir"' EXIT
. "$(dirname "$0")/../../tools/swiftlet/tests/sim_and_gcs.sh"
start_sim_and_gcs "$bin" "$dir" 60
sleep 1
node "$tests/page.e2e.mjs" "$url/" "$artifacts"
