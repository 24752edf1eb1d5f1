#!/bin/sh
# The command line's errors say what is wrong and exit non-zero (issue 14): an unknown command
# is named, `pair` without a port is refused, a missing web folder is refused, times print as
# "0.5 s", and --help shows the defaults.
# usage: cli_messages.sh SWIFTLET
set -u
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

if "$bin" frobnicate 2> "$dir/err"; then fail "unknown command accepted"; fi
grep -q "unknown command 'frobnicate'" "$dir/err" || fail "unknown command not named: $(cat "$dir/err")"
if "$bin" link frob 2> "$dir/err"; then fail "unknown link command accepted"; fi
grep -q "unknown command 'link frob'" "$dir/err" || fail "unknown sub-command not named: $(cat "$dir/err")"
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$dir/key"; echo >> "$dir/key"; chmod 600 "$dir/key"
if "$bin" pair --key "$dir/key" > "$dir/out" 2> "$dir/err"; then fail "pair without --port succeeded"; fi
grep -q "pair needs --port" "$dir/err" || fail "pair without --port: $(cat "$dir/err")"
[ -s "$dir/out" ] && fail "pair without --port printed the key"
"$bin" pair --print --key "$dir/key" | grep -q "^key " || fail "pair --print"
if "$bin" gcs --web "$dir/no-such-folder" --key "$dir/key" --seconds 1 2> "$dir/err"; then fail "gcs with a missing --web folder ran"; fi
grep -q "no-such-folder" "$dir/err" || fail "missing web folder not named: $(cat "$dir/err")"
if "$bin" link status --address 127.0.0.1:9 --key "$dir/key" --timeout 0.5 2> "$dir/err"; then fail "status without a drone"; fi
grep -q "within 0.5 s" "$dir/err" || fail "time not printed as '0.5 s': $(cat "$dir/err")"
"$bin" link status --help | grep -q "timeout.*=2" || fail "--help does not show the default timeout"
echo "cli messages: ok"
