#!/bin/bash
# scripts/demo.sh (make demo): with free ports it prints the URL only once the page answers and
# stops cleanly on Ctrl-C; with the HTTP port taken it says so, prints no URL and exits non-zero.
# usage: demo_script.sh SWIFTLET DEMO_SH
set -u
bin=$1; demo=$2
dir=$(mktemp -d)
export XDG_CONFIG_HOME=$dir  # a fresh link key, not the user's
base=$(( 21000 + $$ % 20000 ))
export PORT=$base DRONE_PORT=$((base + 1)) VIDEO_PORT=$((base + 2))
blocker=""
trap 'kill $demo_pid $blocker 2>/dev/null; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

bash "$demo" "$bin" > "$dir/out" 2> "$dir/err" &
demo_pid=$!
for _ in $(seq 1 100); do grep -q "open http" "$dir/out" && break; sleep 0.1; done
grep -q "open http://127.0.0.1:$PORT/" "$dir/out" || fail "no URL: $(cat "$dir/out" "$dir/err")"
exec 3<>"/dev/tcp/127.0.0.1/$PORT" || fail "the printed URL does not answer"
printf 'GET / HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n' >&3
head -c 12 <&3 | grep -q " 200" || fail "the page is not served"
exec 3<&-
kill -TERM $demo_pid  # as Ctrl-C (a background job of a script ignores SIGINT)
wait $demo_pid || fail "the demo did not stop cleanly (exit $?)"
grep -q "demo stopped" "$dir/out" || fail "no 'demo stopped'"

# The HTTP port taken by another program: an error, no URL, a non-zero exit.
python3 -c "import socket,time; s=socket.socket(); s.bind(('127.0.0.1', $PORT)); s.listen(); time.sleep(60)" &
blocker=$!
sleep 0.5
if bash "$demo" "$bin" > "$dir/out2" 2> "$dir/err2"; then fail "the demo exited 0 with its port taken"; fi
grep -q "open http" "$dir/out2" && fail "a URL was printed although the ground station did not start"
grep -q "ground station did not start" "$dir/err2" || fail "no clear error: $(cat "$dir/err2")"
echo "demo script: ok"
