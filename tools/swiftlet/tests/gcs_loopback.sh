#!/bin/sh
# End-to-end over loopback: `swiftlet sim` (drone with camera) and `swiftlet gcs` (ground
# station). The page's files, the drone's telemetry as JSON, and ~25 FPS of MJPEG must be
# served; a traversal attempt must be refused.
# usage: gcs_loopback.sh SWIFTLET
set -u
bin=$1
dir=$(mktemp -d); sim=""; gcs=""
trap 'kill $sim $gcs 2>/dev/null; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; cat "$dir/gcs.err" "$dir/sim.err" >&2 2>/dev/null; exit 1; }
command -v curl >/dev/null || fail "curl missing (scripts/install-deps.sh installs it)"
. "$(dirname "$0")/sim_and_gcs.sh"
start_sim_and_gcs "$bin" "$dir" 8
for i in $(seq 1 50); do curl -s -o /dev/null "$url/" && break; sleep 0.1; done
curl -s "$url/" | grep -q "Swiftlet ground station" || fail "index.html"
curl -s "$url/js/main.js" | grep -q "t: .pilot." || fail "js/main.js"
sleep 1
curl -s "$url/api/telemetry" | grep -q '"state":"DISARMED"' || fail "telemetry"
code=$(curl -s -o /dev/null -w '%{http_code}' --path-as-is "$url/../../etc/passwd")
[ "$code" = "400" ] || fail "traversal answered $code"
curl -s --max-time 2 "$url/video.mjpeg" -o "$dir/stream" 
parts=$(grep -a -c "^--swiftletframe" "$dir/stream")
# SWIFTLET_MIN_FPS: lower in sanitizer builds (set by tools/swiftlet/CMakeLists.txt, which says why).
min_parts=$(( ${SWIFTLET_MIN_FPS:-18} * 2 - 1 ))
[ "${parts:-0}" -ge "$min_parts" ] || fail "only ${parts:-0} MJPEG parts in 2 s (at least $min_parts expected)"
echo "ok: $parts MJPEG parts in 2 s"
