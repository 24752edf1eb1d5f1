# Sourced by the count-*-instructions.sh scripts: instructions per call of the functions a probe
# marks (callgrind --toggle-collect), from one probe run.
# usage: callgrind_per_call PROBE 'NAMESPACE::measure_*' MODE N OUTDIR
callgrind_per_call() {
  local probe=$1 pattern=$2 mode=$3 n=$4 out=$5 total
  valgrind --tool=callgrind --toggle-collect="$pattern" \
    --callgrind-out-file="$out/$mode.out" "$probe" "$mode" "$n" >/dev/null 2>&1
  total=$(awk '/^(summary|totals):/ {print $2; exit}' "$out/$mode.out")
  awk -v t="$total" -v n="$n" 'BEGIN { printf "%.0f", t / n }'
}
