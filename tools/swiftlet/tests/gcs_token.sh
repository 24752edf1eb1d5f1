#!/bin/sh
# `swiftlet gcs` served beyond localhost (0.0.0.0) prints a URL with a token; requests without
# it, or with a wrong one, get 401; the printed URL works and sets the cookie that later
# requests use.
# usage: gcs_token.sh SWIFTLET
set -u
bin=$1
dir=$(mktemp -d); gcs=""
trap 'kill $gcs 2>/dev/null; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; cat "$dir/gcs.err" >&2 2>/dev/null; exit 1; }
command -v curl >/dev/null || fail "curl missing (scripts/install-deps.sh installs it)"
(umask 077; head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$dir/key")
port=$(( 20000 + ($$ + 7) % 20000 ))
"$bin" gcs --http "0.0.0.0:$port" --drone 127.0.0.1:9 --video 127.0.0.1:$((port + 1)) \
  --key "$dir/key" --seconds 6 2> "$dir/gcs.err" &
gcs=$!
token=""
for i in $(seq 1 50); do
  token=$(sed -n 's/.*?token=\([0-9a-f]*\).*/\1/p' "$dir/gcs.err")
  [ -n "$token" ] && break; sleep 0.1
done
[ ${#token} -eq 32 ] || fail "no 32-character token printed"
base="http://127.0.0.1:$port"
for i in $(seq 1 30); do curl -s -o /dev/null "$base/" && break; sleep 0.1; done
code=$(curl -s -o /dev/null -w '%{http_code}' "$base/")
[ "$code" = "401" ] || fail "no token answered $code"
code=$(curl -s -o /dev/null -w '%{http_code}' "$base/api/telemetry?token=0123")
[ "$code" = "401" ] || fail "wrong token answered $code"
curl -s -c "$dir/cookies" "$base/?token=$token" | grep -q "Swiftlet ground station" || fail "the printed URL"
code=$(curl -s -b "$dir/cookies" -o /dev/null -w '%{http_code}' "$base/js/main.js")
[ "$code" = "200" ] || fail "the cookie answered $code"
echo "ok: token required and accepted"
