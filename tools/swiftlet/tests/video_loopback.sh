#!/bin/sh
# End-to-end over loopback: `swiftlet sim` renders, encodes, chunks and streams its camera;
# `swiftlet video watch` reassembles and decodes it. Loopback loses nothing, so every frame
# must arrive complete at about 25 FPS.
# usage: video_loopback.sh SWIFTLET
set -u
bin=$1
dir=$(mktemp -d)
port=$(( 20000 + $$ % 20000 ))
vport=$(( port + 1 ))
trap 'kill $sim 2>/dev/null; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; cat "$dir/watch.json" "$dir/sim.err" >&2 2>/dev/null; exit 1; }

"$bin" sim --address "127.0.0.1:$port" --key "$dir/key" --video-to "127.0.0.1:$vport" --duration 6 \
  > "$dir/sim.out" 2> "$dir/sim.err" &
sim=$!
"$bin" video watch --address "127.0.0.1:$vport" --seconds 4 --json --save-last "$dir/last.jpg" > "$dir/watch.json" \
  || fail "watch"
value() { sed -n "s/.*\"$1\":\([0-9.]*\).*/\1/p" "$dir/watch.json"; }
shown=$(value frames_shown)
complete=$(value frames_complete)
malformed=$(value malformed)
# SWIFTLET_MIN_FPS: lower in sanitizer builds (set by tools/swiftlet/CMakeLists.txt, which says why).
min_fps=${SWIFTLET_MIN_FPS:-19}
[ "${shown:-0}" -ge $((min_fps * 4)) ] || fail "only ${shown:-0} frames in 4 s (at least $((min_fps * 4)) expected)"
[ "$shown" = "$complete" ] || fail "$complete of $shown frames complete over loopback"
[ "$malformed" = "0" ] || fail "$malformed malformed datagrams"
[ "$(value width)" = "640" ] || fail "not VGA"
[ -s "$dir/last.jpg" ] || fail "no last frame saved"
echo "ok: $shown frames, all complete"
