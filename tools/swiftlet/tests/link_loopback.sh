#!/bin/sh
# End-to-end over loopback: `swiftlet sim` as the drone, `swiftlet link` as the ground client.
# Checks status, a parameter write read back, a refused write, a wrong key, and a scripted
# flight that arms, then the drone's own failsafe once the script (and the commands) stop; then
# several ground programs at once: a script flying, status and record beside it, and a second
# script that is told it is not the pilot.
# usage: link_loopback.sh SWIFTLET
set -u
bin=$1
dir=$(mktemp -d)
port=$(( 20000 + $$ % 20000 ))
addr="127.0.0.1:$port"
trap 'kill $sim 2>/dev/null; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$bin" sim --address "$addr" --key "$dir/key" --duration 38 --json > "$dir/sim.json" 2> "$dir/sim.err" &
sim=$!
for i in 1 2 3 4 5 6 7 8 9 10; do [ -f "$dir/key" ] && break; sleep 0.2; done
sleep 0.5
A="--address $addr --key $dir/key"

"$bin" link status $A > "$dir/status" || fail "status"
grep -q "DISARMED" "$dir/status" || fail "status: $(cat "$dir/status")"
grep -q "battery 4\.[0-9][0-9] V (1S, ok)" "$dir/status" || fail "status battery: $(cat "$dir/status")"
"$bin" link param set ang.roll.kp 4.25 $A | grep -q "4.25" || fail "param set"
"$bin" link param get ang.roll.kp $A | grep -q "4.25" || fail "param read-back"
if "$bin" link param set mix.idle 0.9 $A > "$dir/refused" 2>&1; then fail "out-of-range set accepted"; fi
grep -q "outside the parameter's range" "$dir/refused" || fail "refusal reason"
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$dir/wrong"; echo >> "$dir/wrong"; chmod 600 "$dir/wrong"
if "$bin" link status --address "$addr" --key "$dir/wrong" --timeout 0.5 2> "$dir/wrongkey"; then fail "wrong key answered"; fi

printf 't,throttle,roll,pitch,yaw,arm,mode\n0,0,0,0,0,0,angle\n1.4,0,0,0,0,1,angle\n1.8,0.75,0,0,0,1,angle\n3.5,0.75,0,0,0,1,angle\n' > "$dir/script.csv"
"$bin" link fly --script "$dir/script.csv" --record "$dir/rec.csv" $A > /dev/null || fail "fly"
grep -q ",ARMED," "$dir/rec.csv" || fail "never armed"
sleep 1.2  # commands stopped: the drone must be in failsafe now
"$bin" link status $A | grep -q "FAILSAFE" || fail "no failsafe after the link went quiet"
"$bin" link record --out "$dir/rec2.csv" --seconds 1 $A 2> /dev/null || fail "record"
[ "$(wc -l < "$dir/rec2.csv")" -gt 30 ] || fail "record wrote too few rows"
printf 't,throttle,roll,pitch,yaw,arm,mode\n0,0,0,0,0,0,angle\n4,0,0,0,0,0,angle\n' > "$dir/hold.csv"
printf 't,throttle,roll,pitch,yaw,arm,mode\n0,0,0,0,0,1,angle\n1.5,0,0,0,0,1,angle\n' > "$dir/hijack.csv"
"$bin" link fly --script "$dir/hold.csv" --record "$dir/rec3.csv" $A > /dev/null 2> "$dir/pilot.err" &
pilot=$!
sleep 0.8
"$bin" link status $A > "$dir/beside" || fail "status beside a flying script"
"$bin" link record --out "$dir/rec4.csv" --seconds 1 $A 2> /dev/null || fail "record beside a flying script"
[ "$(wc -l < "$dir/rec4.csv")" -gt 30 ] || fail "record beside a flying script wrote too few rows"
"$bin" link fly --script "$dir/hijack.csv" $A > /dev/null 2> "$dir/hijack.err" || fail "second script"
grep -q "not the pilot" "$dir/hijack.err" || fail "the second script was not told it is not the pilot"
wait $pilot || fail "the flying script failed beside the others"
grep -q "not the pilot" "$dir/pilot.err" && fail "the pilot was told it is not the pilot"
"$bin" link fly --script "$dir/hold.csv" $A > /dev/null 2> "$dir/int.err" &
flying=$!
sleep 1
kill -INT $flying
if wait $flying; then fail "an interrupted link fly exited 0"; fi
grep -q "interrupted" "$dir/int.err" || fail "an interrupted link fly did not say so"
# The shipped example script: a hop that arms, climbs, hovers, lands and disarms.
example="$(dirname "$0")/../examples/hop.csv"
"$bin" link fly --script "$example" --record "$dir/hop.csv" $A > /dev/null 2>&1 || fail "the example script"
grep -q ",ARMED," "$dir/hop.csv" || fail "the example script never armed"
tail -n 1 "$dir/hop.csv" | grep -q ",DISARMED," || fail "the example script did not end disarmed"
awk -F, 'NR > 1 && $21 > 0.3 { up = 1 } END { exit !up }' "$dir/hop.csv" || fail "the example hop never left the ground"
wait $sim
grep -q '"rejected":' "$dir/sim.json" || fail "sim summary"
echo "link loopback: ok ($(cat "$dir/sim.json"))"
