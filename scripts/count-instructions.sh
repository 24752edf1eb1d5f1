#!/usr/bin/env bash
# Instructions per call of the flight core's hot paths, counted by callgrind. Unlike timings,
# these counts repeat exactly on a shared, noisy machine (same binary, same inputs).
# usage: scripts/count-instructions.sh [PATH/TO/core_step_probe] [N]
set -euo pipefail
probe=${1:-build-release/bin/core_step_probe}
n=${2:-20000}
command -v valgrind >/dev/null || { echo "error: valgrind not installed (scripts/install-deps.sh)" >&2; exit 1; }
[ -x "$probe" ] || { echo "error: $probe not built (make bench builds it)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# shellcheck source=callgrind-count.sh
. "$(dirname "$0")/callgrind-count.sh"
count() { callgrind_per_call "$probe" 'swiftlet::bench::measure_*' "$1" "$n" "$out"; }

echo "instructions per call (callgrind, x86-64 host, $n calls each):"
step=$(count step)
step_fixed=$(count step-fixed)
step_stub=$(count step-stub)
m6=$(count madgwick6)
m9=$(count madgwick9)
i6=$(count inertial6)
i9=$(count inertial9)
pid_float=$(count pid-float)
pid_fixed=$(count pid-fixed)
mixer=$(count mixer)
printf '  %-44s %8s\n' "full control step (inertial AHRS, float PID)" "$step"
printf '  %-44s %8s\n' "full control step (inertial AHRS, Q15.16 PID)" "$step_fixed"
printf '  %-44s %8s\n' "control step without estimator (truth stub)" "$step_stub"
for row in "Madgwick 6-axis:$m6" "Madgwick 9-axis:$m9" "inertial 6-axis:$i6" "inertial 9-axis:$i9"; do
  label=${row%%:*}; value=${row##*:}
  awk -v l="$label" -v v="$value" -v s="$step_stub" 'BEGIN {
    printf "  %-44s %8d  (%.2f x the control step without estimator)\n", l " update", v, v / s }'
done
printf '  %-44s %8s\n' "hybrid PID, one axis, float" "$pid_float"
printf '  %-44s %8s\n' "hybrid PID, one axis, Q15.16" "$pid_fixed"
printf '  %-44s %8s\n' "mixer" "$mixer"
awk -v s="$step" -v c=240e6 -v r=400 'BEGIN {
  printf "  at 1 instruction/cycle on a 240 MHz core, one step is %.1f us = %.2f %% of a %d Hz period\n",
         s / 240, 100 * s * r / c, r }'
