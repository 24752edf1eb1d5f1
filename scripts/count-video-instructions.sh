#!/usr/bin/env bash
# Instructions per VGA frame of the drone's video work (the JPEG scanner's resync index, and the
# whole chunker with and without parity), counted by callgrind over the synthetic sequence, and
# what that would cost one 240 MHz ESP32-S3 core at 25 FPS at one instruction per cycle (an
# estimate: x86-64 instructions, not Xtensa cycles).
# usage: scripts/count-video-instructions.sh [PATH/TO/video_probe] [FRAMES]
set -euo pipefail
probe=${1:-build-release/bin/video_probe}
n=${2:-50}
command -v valgrind >/dev/null || { echo "error: valgrind not installed (scripts/install-deps.sh)" >&2; exit 1; }
[ -x "$probe" ] || { echo "error: $probe not built (make bench builds it)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# shellcheck source=callgrind-count.sh
. "$(dirname "$0")/callgrind-count.sh"
count() { callgrind_per_call "$probe" 'swiftlet::videobench::measure_*' "$1" "$n" "$out"; }

echo "instructions per VGA frame (callgrind, x86-64 host, $n frames of the synthetic sequence):"
for mode in index chunk chunk-fec2 chunk-fec4; do
  v=$(count "$mode")
  awk -v m="$mode" -v v="$v" 'BEGIN {
    printf "  %-12s %10d  = %5.2f %% of a 240 MHz core at 25 FPS\n", m, v, 100 * v * 25 / 240e6 }'
done
