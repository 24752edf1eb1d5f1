#!/usr/bin/env bash
# make demo: the simulated drone (with camera) and the ground station, the URL printed, both
# stopped on Ctrl-C. Expects a built tree (the Makefile builds first).
set -euo pipefail
bin=${1:-build/bin/swiftlet}
[ -x "$bin" ] || { echo "error: $bin not built (run make)" >&2; exit 1; }
pids=()
stop() {
  trap - INT TERM EXIT
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  echo "demo stopped"
}
trap stop INT TERM EXIT
"$bin" sim &
pids+=($!)
sleep 0.5  # the simulator creates the link key on its first run
"$bin" gcs &
pids+=($!)
sleep 0.5
echo
echo "  Swiftlet demo: open http://127.0.0.1:8080/   (Ctrl-C stops the drone and the ground station)"
echo
wait -n "${pids[@]}" || true
