#!/bin/sh
# Runs the browser tests (page.e2e.mjs, flight.e2e.mjs, then stale.e2e.mjs, which kills the
# sim) against one `swiftlet sim` + `swiftlet gcs` on loopback.
# usage: page_e2e.sh SWIFTLET WEB_DIR ARTIFACT_DIR
set -u
bin=$1; web=$2; artifacts=$3; tests=$web/tests
[ -x /usr/bin/chromium ] || { echo "FAIL: /usr/bin/chromium missing (scripts/install-deps.sh installs it)"; exit 1; }
[ -d "$web/node_modules/playwright-core" ] || { echo "FAIL: playwright-core missing (scripts/install-deps.sh runs npm ci)"; exit 1; }
dir=$(mktemp -d); sim=""; gcs=""
trap 'kill $sim $gcs 2>/dev/null; rm -rf "$dir"' EXIT
. "$(dirname "$0")/../../tools/swiftlet/tests/sim_and_gcs.sh"
start_sim_and_gcs "$bin" "$dir" 150
sleep 1
node "$tests/page.e2e.mjs" "$url/" "$artifacts" || exit 1
node "$tests/flight.e2e.mjs" "$url/" "$artifacts" || { tail -n 5 "$dir/gcs.err" "$dir/sim.err"; exit 1; }
# One flight-log format: the CLI's recording has the page's header, and 50 rows a second.
"$bin" link record --out "$dir/cli.csv" --seconds 2 --address "127.0.0.1:$_port" --key "$dir/key" 2> /dev/null ||
  { echo "FAIL: swiftlet link record beside the page"; exit 1; }
[ "$(head -n 1 "$dir/cli.csv")" = "$(head -n 1 "$artifacts/flight.csv")" ] ||
  { echo "FAIL: the CLI's and the page's flight logs differ: $(head -n 1 "$dir/cli.csv")"; exit 1; }
rows=$(( $(wc -l < "$dir/cli.csv") - 1 ))
[ "$rows" -ge 96 ] || { echo "FAIL: link record wrote $rows rows in 2 s (50 Hz telemetry)"; exit 1; }
node "$tests/stale.e2e.mjs" "$url/" "$sim" || exit 1
