#!/usr/bin/env bash
# Float divides and square roots executed per call of a probe's measured function, counted by
# callgrind on x86-64 and attributed to the function (inlined code counts in its caller).
# The ESP32-S3's FPU has no divide or square-root instruction: each one on the host is a
# ~29-instruction (divide) or ~46-instruction (square root) library call on the drone.
# The probe must be a static, non-PIE executable, so that the addresses callgrind reports are
# the addresses objdump prints (the libm code included).
# usage: scripts/count-float-divides.sh PROBE MODE [N]
#   prints "total <divides> <square roots>" then one line per function with either
set -euo pipefail
probe=$1
mode=$2
n=${3:-2000}
command -v valgrind >/dev/null || { echo "error: valgrind not installed (scripts/install-deps.sh)" >&2; exit 1; }
command -v objdump >/dev/null || { echo "error: objdump (binutils) not installed" >&2; exit 1; }
[ -x "$probe" ] || { echo "error: $probe not built" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Every float divide and square-root instruction of the image: SSE, AVX and x87 forms.
objdump -d --no-show-raw-insn "$probe" |
  awk '$1 ~ /^[0-9a-f]+:$/ {
         op = $2
         if (op ~ /^v?(div|sqrt)(ss|sd|ps|pd)$/ || op ~ /^f(i?div|sqrt)/) {
           kind = op ~ /div/ ? "div" : "sqrt"
           sub(/:$/, "", $1); print "0x" $1, kind
         }
       }' >"$out/ops"

valgrind --tool=callgrind --toggle-collect='swiftlet::bench::measure_*' --dump-instr=yes \
  --compress-strings=no --compress-pos=no --callgrind-out-file="$out/cg" "$probe" "$mode" "$n" \
  >/dev/null 2>&1 || { echo "error: $probe $mode failed under callgrind" >&2; exit 1; }

# Cost lines are "address line Ir"; the line after "calls=" is a call's inclusive cost, not an
# execution of the instruction at that address, so it is skipped.
awk -v n="$n" '
  FNR == NR { kind[$1] = $2; next }
  /^fn=/ { fn = substr($0, 4); next }
  /^calls=/ { skip = 1; next }
  /^0x/ {
    if (skip) { skip = 0; next }
    k = kind[$1]
    if (k != "") { count[fn, k] += $NF; seen[fn] = 1; total[k] += $NF }
  }
  END {
    printf "total %.3f %.3f\n", total["div"] / n, total["sqrt"] / n
    for (f in seen) printf "%s\t%.3f %.3f\n", f, count[f, "div"] / n, count[f, "sqrt"] / n
  }' "$out/ops" "$out/cg"
