#!/bin/sh
# The battery warning on the page: `swiftlet sim` flies the default vehicle with a 10 mAh pack
# (it drains in seconds instead of minutes), and battery.e2e.mjs climbs until the drone says the
# pack is low, then critical.
# usage: battery_e2e.sh SWIFTLET WEB_DIR ARTIFACT_DIR
set -u
bin=$1; web=$2; artifacts=$3
[ -x /usr/bin/chromium ] || { echo "FAIL: /usr/bin/chromium missing (scripts/install-deps.sh installs it)"; exit 1; }
[ -d "$web/node_modules/playwright-core" ] || { echo "FAIL: playwright-core missing (scripts/install-deps.sh runs npm ci)"; exit 1; }
dir=$(mktemp -d); sim=""; gcs=""
trap 'kill $sim $gcs 2>/dev/null; rm -rf "$dir"' EXIT
sed 's/"capacity_ah": 0.45/"capacity_ah": 0.01/' "$web/../sim/vehicles/micro_s3_cam.json" > "$dir/small_pack.json"
grep -q '"capacity_ah": 0.01' "$dir/small_pack.json" || { echo "FAIL: micro_s3_cam.json's capacity_ah is no longer 0.45"; exit 1; }
. "$(dirname "$0")/../../tools/swiftlet/tests/sim_and_gcs.sh"
start_sim_and_gcs "$bin" "$dir" 90 --vehicle "$dir/small_pack.json"
sleep 1
node "$web/tests/battery.e2e.mjs" "$url/" "$artifacts" || { tail -n 5 "$dir/gcs.err" "$dir/sim.err"; exit 1; }
