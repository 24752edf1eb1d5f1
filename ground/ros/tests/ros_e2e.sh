#!/bin/sh
# ros.end_to_end: a ROS master of its own on a free loopback port, `swiftlet sim` and
# `swiftlet gcs --ros`; then a roscpp node watches and flies (ros_check), `rosbag record` takes
# 10 s of the topics and `rosbag info` must count them at their rates, and the ground station's
# own figures (Joy refused, capture-to-publish latency) are checked from its exit line.
# usage: ros_e2e.sh SWIFTLET ROS_CHECK
set -u
bin=$1; check=$2
command -v roscore >/dev/null || { echo "FAIL: roscore missing (scripts/install-deps.sh installs ROS)"; exit 1; }
dir=$(mktemp -d); core=""; sim=""; gcs=""
cleanup() {
  [ -n "$gcs" ] && kill "$gcs" 2>/dev/null
  [ -n "$sim" ] && kill "$sim" 2>/dev/null
  if [ -n "$core" ]; then
    # roscore stops rosmaster and rosout on TERM; each runs in a session of its own, so any
    # left are found by their log folder (inside $dir) and killed.
    kill -TERM "$core" 2>/dev/null
    for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$core" 2>/dev/null || break; sleep 0.3; done
    kill -KILL "$core" 2>/dev/null
    pkill -KILL -f "__log:=$dir/" 2>/dev/null
  fi
  [ -n "$gcs" ] && wait "$gcs" 2>/dev/null
  [ -n "$sim" ] && wait "$sim" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
port=$(( 21000 + $$ % 20000 ))
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_HOSTNAME=127.0.0.1 ROS_HOME="$dir/ros" ROS_LOG_DIR="$dir/log"
roscore -p "$port" > "$dir/roscore.log" 2>&1 &
core=$!
up=0
for _ in $(seq 100); do rostopic list > /dev/null 2>&1 && { up=1; break; }; sleep 0.2; done
[ $up = 1 ] || { echo "FAIL: roscore did not start"; tail -5 "$dir/roscore.log"; exit 1; }

sport=$(( port + 1 )); vport=$(( port + 2 )); hport=$(( port + 3 ))
"$bin" sim --address "127.0.0.1:$sport" --key "$dir/key" --video-to "127.0.0.1:$vport" --duration 120 \
  > /dev/null 2> "$dir/sim.err" &
sim=$!
for _ in $(seq 20); do [ -f "$dir/key" ] && break; sleep 0.2; done
"$bin" gcs --ros --drone "127.0.0.1:$sport" --video "127.0.0.1:$vport" --http "127.0.0.1:$hport" \
  --key "$dir/key" --seconds 110 2> "$dir/gcs.err" &
gcs=$!
sleep 2
grep -q "ROS topics under /swiftlet" "$dir/gcs.err" || { echo "FAIL: gcs --ros did not start"; cat "$dir/gcs.err"; exit 1; }

# From the station's own telemetry: the drone's yaw (to compare with imu/data's orientation),
# the rate its camera sends at and the telemetry rate the station receives -- the rates ROS must
# match (a sanitizer build's simulator renders fewer than the nominal 25 FPS).
sleep 2
set -- $(curl -s "http://127.0.0.1:$hport/api/telemetry" |
  python3 -c 'import json, sys; t = json.load(sys.stdin); print(t["yaw_deg"], t["video"]["sent_fps"], t["gcs"]["link_rx_hz"])')
yaw=${1:-}; fps=${2:-0}; telemetry_hz=${3:-0}
[ -n "$yaw" ] || { echo "FAIL: no telemetry from the station"; exit 1; }
echo "the station: the drone sends ${fps} FPS and ${telemetry_hz} telemetry/s; yaw ${yaw} deg"
"$check" watch 6 "$fps" "$yaw" "$telemetry_hz" || { tail -5 "$dir/gcs.err"; exit 1; }
rosbag record -q -O "$dir/run.bag" --duration=10 /swiftlet/imu/data /swiftlet/camera/image/compressed \
  /swiftlet/diagnostics > "$dir/rosbag.log" 2>&1 || { echo "FAIL: rosbag record"; cat "$dir/rosbag.log"; exit 1; }
rosbag info "$dir/run.bag" > "$dir/info.txt" 2>&1 || { echo "FAIL: rosbag info"; cat "$dir/info.txt"; exit 1; }
count() { grep "$1 " "$dir/info.txt" | sed -n 's/.* \([0-9][0-9]*\) msgs.*/\1/p' | head -n 1; }
imu=$(count /swiftlet/imu/data); images=$(count /swiftlet/camera/image/compressed); diag=$(count /swiftlet/diagnostics)
echo "rosbag 10 s: imu/data ${imu:-0}, camera/image/compressed ${images:-0}, diagnostics ${diag:-0} messages"
# 10 s at the telemetry rate, the camera's and 1 Hz; rosbag's start and stop cut a few off
# either end (within -12 % ... +4 %).
within() { python3 -c "import sys; n, rate = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if 8.8 * rate <= n <= 10.4 * rate else 1)" "$1" "$2"; }
within "${imu:-0}" "$telemetry_hz" || { echo "FAIL: imu/data count at ${telemetry_hz} Hz"; cat "$dir/info.txt"; exit 1; }
# The camera's rate drifts under a loaded sanitizer build (CI: 8.6 FPS before the bag, 7.2 after,
# ~10.6 during it), so the bag's image count is only bounded loosely by the rates read before and
# after; the watch above checks, frame for frame, that every frame shown is published.
fps_after=$(curl -s "http://127.0.0.1:$hport/api/telemetry" | python3 -c 'import json, sys; print(json.load(sys.stdin)["video"]["sent_fps"])')
python3 -c "import sys; n, a, b = map(float, sys.argv[1:]); sys.exit(0 if 5.0 * min(a, b) <= n <= 20.0 * max(a, b) else 1)" "${images:-0}" "$fps" "${fps_after:-0}" ||
  { echo "FAIL: image count at ${fps} then ${fps_after} FPS"; cat "$dir/info.txt"; exit 1; }
[ "${diag:-0}" -ge 8 ] && [ "${diag:-0}" -le 11 ] || { echo "FAIL: diagnostics count"; cat "$dir/info.txt"; exit 1; }

"$check" fly || { tail -5 "$dir/gcs.err"; exit 1; }
"$check" page-vs-ros "$hport" || { tail -5 "$dir/gcs.err"; exit 1; }
kill -TERM "$gcs" 2>/dev/null
wait "$gcs"
gcs=""
grep "ROS:" "$dir/gcs.err"
refused=$(sed -n 's/.* Joy [0-9]* flown-eligible, \([0-9]*\) refused.*/\1/p' "$dir/gcs.err")
[ "${refused:-0}" -ge 3 ] || { echo "FAIL: the broken Joy messages were not refused and counted"; cat "$dir/gcs.err"; exit 1; }
not_pilot=$(sed -n 's/.* refused, \([0-9]*\) while another source flew.*/\1/p' "$dir/gcs.err")
[ "${not_pilot:-0}" -ge 10 ] || { echo "FAIL: ROS input was not refused while the page flew"; cat "$dir/gcs.err"; exit 1; }
echo "ok: ROS watched, recorded and flew the simulated drone"
