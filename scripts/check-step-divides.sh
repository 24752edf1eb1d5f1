#!/usr/bin/env bash
# Fails when the flight core's per-step path executes a float divide or square root it is not
# allowed (docs/core.md, "Divides and square roots"). Counts are callgrind's, on x86-64, per
# call of each probe workload (scripts/count-float-divides.sh); on the ESP32-S3 each one would
# be a library call. The budget is zero everywhere: a count below 0.005 per call comes from
# work done once (an estimator's first attitude: 2 in a run) or once per loop
# statistics window (LoopStats::close_window: 1 per 400 steps), never from the step itself.
# usage: scripts/check-step-divides.sh [PATH/TO/core_step_probe_static]
set -euo pipefail
probe=${1:-build/bin/core_step_probe_static}
here=$(dirname "$0")
n=4000
tolerance=0.005

# The counter must see the canary's one divide and one square root per call, or a zero below
# would prove nothing.
read -r _ div sqrt < <("$here/count-float-divides.sh" "$probe" canary "$n" | head -1)
if ! awk -v d="$div" -v s="$sqrt" 'BEGIN { exit !(d == 1 && s == 1) }'; then
  echo "error: the counter saw $div divides and $sqrt square roots in the canary, not 1 and 1" >&2
  exit 1
fi

status=0
printf '%-16s %9s %9s  (per call, x86-64, %d calls)\n' workload divides sqrt "$n"
for mode in step step-fixed step-stub pid-float mixer mixer-saturated \
            madgwick6 madgwick9 inertial6 inertial9; do
  result=$("$here/count-float-divides.sh" "$probe" "$mode" "$n")
  read -r _ div sqrt <<<"$(head -1 <<<"$result")"
  printf '%-16s %9s %9s\n' "$mode" "$div" "$sqrt"
  if ! awk -v d="$div" -v s="$sqrt" -v t="$tolerance" 'BEGIN { exit !(d < t && s < t) }'; then
    echo "FAIL: $mode executes divides or square roots on its per-step path; where:" >&2
    tail -n +2 <<<"$result" | sort -t$'\t' -k2 -r | sed 's/^/  /' >&2
    status=1
  fi
done
exit $status
