#!/bin/sh
# mavlink.end_to_end: `swiftlet sim` and `swiftlet gcs --mavlink`; a node-mavlink ground station
# (peer/qgc.mjs) connects as QGroundControl does, checks the parameters against
# `swiftlet link param list`, sets a gain, is refused arming with the throttle up, arms, climbs,
# stops sending and watches the failsafe land and disarm -- while garbage floods the MAVLink
# port and the station's telemetry rate is checked not to drop. Then the parameter download at
# 0 % and 10 % loss, and the station's own MAVLink figures from its exit line.
# usage: mavlink_e2e.sh SWIFTLET PEER_DIR
set -u
bin=$1; peer=$2
command -v node >/dev/null || { echo "FAIL: node missing (scripts/install-deps.sh)"; exit 1; }
[ -d "$peer/node_modules/node-mavlink" ] || { echo "FAIL: node-mavlink missing: run scripts/install-deps.sh"; exit 1; }
dir=$(mktemp -d); sim=""; gcs=""; flood=""
cleanup() {
  [ -n "$flood" ] && kill "$flood" 2>/dev/null
  [ -n "$gcs" ] && kill "$gcs" 2>/dev/null
  [ -n "$sim" ] && kill "$sim" 2>/dev/null
  [ -n "$gcs" ] && wait "$gcs" 2>/dev/null
  [ -n "$sim" ] && wait "$sim" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
base=$(( 22000 + $$ % 20000 ))
sport=$base; vport=$(( base + 1 )); hport=$(( base + 2 )); mport=$(( base + 3 )); qport=$(( base + 4 )); q2port=$(( base + 5 ))
"$bin" sim --address "127.0.0.1:$sport" --key "$dir/key" --video-to "127.0.0.1:$vport" --duration 150 \
  > /dev/null 2> "$dir/sim.err" &
sim=$!
for _ in $(seq 20); do [ -f "$dir/key" ] && break; sleep 0.2; done
"$bin" gcs --mavlink --mavlink-listen "127.0.0.1:$mport" --mavlink-target "127.0.0.1:$qport" \
  --drone "127.0.0.1:$sport" --video "127.0.0.1:$vport" --http "127.0.0.1:$hport" --key "$dir/key" --seconds 140 \
  2> "$dir/gcs.err" &
gcs=$!
sleep 2
grep -q "MAVLink 2 vehicle 1 on 127.0.0.1:$mport" "$dir/gcs.err" || { echo "FAIL: gcs --mavlink did not start"; cat "$dir/gcs.err"; exit 1; }
"$bin" link param list --json --address "127.0.0.1:$sport" --key "$dir/key" > "$dir/params.json" ||
  { echo "FAIL: swiftlet link param list"; exit 1; }

rate() { curl -s "http://127.0.0.1:$hport/api/telemetry" | python3 -c 'import json, sys; print(json.load(sys.stdin)["gcs"]["link_rx_hz"])'; }
before=$(rate)
(cd "$peer" && node qgc.mjs flood "$mport" 25) > "$dir/flood.out" 2>&1 &
flood=$!
sleep 3
during=$(rate)
(cd "$peer" && node qgc.mjs fly "$mport" "$qport" "$dir/params.json") || { tail -5 "$dir/gcs.err"; exit 1; }
wait "$flood"; flood=""
cat "$dir/flood.out"
echo "the station's telemetry: ${before} packets/s before the flood, ${during} during it"
python3 -c "import sys; b, d = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if d >= 0.9 * b and b > 40 else 1)" "$before" "$during" ||
  { echo "FAIL: the garbage flood disturbed the telemetry rate"; exit 1; }

(cd "$peer" && node qgc.mjs params "$mport" "$q2port" 0) || exit 1
(cd "$peer" && node qgc.mjs params "$mport" "$q2port" 0.1) || exit 1

kill -TERM "$gcs" 2>/dev/null
wait "$gcs"
gcs=""
grep "MAVLink:" "$dir/gcs.err"
dropped=$(sed -n 's/.* frames accepted, \([0-9]*\) dropped.*/\1/p' "$dir/gcs.err")
garbage=$(sed -n 's/.*), \([0-9]*\) garbage bytes.*/\1/p' "$dir/gcs.err")
[ "${dropped:-0}" -ge 1000 ] && [ "${garbage:-0}" -ge 100000 ] ||
  { echo "FAIL: the flood's garbage and broken frames were not counted"; cat "$dir/gcs.err"; exit 1; }
echo "ok: a MAVLink ground station connected, tuned, was refused, armed, flew and saw the failsafe land"
