#!/bin/sh
# Runs libFuzzer harnesses for a while each, from a copy of their seed corpus, and reports
# executions, coverage and findings.
#   fuzz.sh SECONDS WORKDIR "name|binary|corpus|dict|max_len"   one harness (CTest)
#   fuzz.sh SECONDS WORKDIR --all LIST                          every line of LIST (make fuzz)
# Exit status: non-zero when any harness found a crash, a leak, a timeout or ran out of memory;
# its reproducer is left in WORKDIR/NAME/.
set -u
seconds=$1; work=$2; shift 2

run_one() {
  IFS='|' read -r name bin corpus dict max_len <<EOT
$1
EOT
  dir="$work/$name"
  rm -rf "$dir"; mkdir -p "$dir/corpus"
  [ -n "$corpus" ] && [ -d "$corpus" ] && cp -R "$corpus/." "$dir/corpus/"
  set -- -seed=1 -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
         -print_final_stats=1 -artifact_prefix="$dir/"
  [ -n "$dict" ] && set -- "$@" -dict="$dict"
  "$bin" "$@" "$dir/corpus" > "$dir/log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -1)
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$dir/log" | tail -1)
  cov=$(echo "$done_line" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
  ft=$(echo "$done_line" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
  files=$(ls "$dir/corpus" | wc -l)
  if [ "$rc" -eq 0 ]; then verdict="0 crashes, 0 leaks, 0 timeouts"; else verdict="FINDING (exit $rc), see $dir"; fi
  printf '%-22s %6s s  %10s execs  cov %5s  ft %6s  corpus %5s  %s\n' "$name" "$seconds" "${execs:-?}" \
    "${cov:-?}" "${ft:-?}" "$files" "$verdict"
  [ "$rc" -eq 0 ] || tail -40 "$dir/log" >&2
  return "$rc"
}

if [ "${1:-}" = "--all" ]; then
  status=0
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    run_one "$line" || status=1
  done < "$2"
  exit "$status"
fi
run_one "$1"
