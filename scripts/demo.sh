#!/usr/bin/env bash
# make demo: the simulated drone (with camera) and the ground station; the URL is printed once
# both are up and the page answers, and both stop on Ctrl-C. If either cannot start (a port
# taken, say), its error is shown and the demo exits non-zero without printing a URL.
# Ports: PORT (HTTP, 8080), DRONE_PORT (the drone's UDP link, 14650), VIDEO_PORT (14651).
# Expects a built tree (the Makefile builds the CLI first).
set -euo pipefail
bin=${1:-build/bin/swiftlet}
port=${PORT:-8080}
drone_port=${DRONE_PORT:-14650}
video_port=${VIDEO_PORT:-14651}
[ -x "$bin" ] || { echo "error: $bin not built (run make)" >&2; exit 1; }
pids=()
stop() {
  trap - INT TERM EXIT
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  echo "demo stopped"
}
trap 'stop; exit 0' INT TERM  # Ctrl-C: the way a demo is meant to end
trap stop EXIT
alive() { kill -0 "$1" 2>/dev/null; }

"$bin" sim --address "127.0.0.1:$drone_port" --video-to "127.0.0.1:$video_port" &
sim=$!
pids+=("$sim")
sleep 0.5  # the simulator creates the link key on its first run
alive "$sim" || { echo "error: the simulated drone did not start (UDP port $drone_port taken? set DRONE_PORT=...)" >&2; exit 1; }
"$bin" gcs --drone "127.0.0.1:$drone_port" --video "127.0.0.1:$video_port" --http "127.0.0.1:$port" &
gcs=$!
pids+=("$gcs")
# Up means: both processes alive and the page served (bash's /dev/tcp, no curl needed).
up=0
for _ in $(seq 1 50); do
  alive "$sim" && alive "$gcs" || break
  if (exec 3<>"/dev/tcp/127.0.0.1/$port" && printf 'GET / HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n' >&3 &&
      head -c 12 <&3 | grep -q " 200") 2>/dev/null; then
    up=1
    break
  fi
  sleep 0.1
done
if [ "$up" != 1 ]; then
  alive "$gcs" || echo "error: the ground station did not start (HTTP port $port or UDP port $video_port taken? set PORT=... VIDEO_PORT=...)" >&2
  alive "$sim" || echo "error: the simulated drone stopped" >&2
  exit 1
fi
echo
echo "  Swiftlet demo: open http://127.0.0.1:$port/   (Ctrl-C stops the drone and the ground station)"
echo
status=0
wait -n "${pids[@]}" || status=$?
echo "error: one of the demo's processes ended (exit $status)" >&2
exit 1
