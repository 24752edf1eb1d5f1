#!/usr/bin/env bash
# Instructions per received datagram on the link's admission path (header, replay window,
# HMAC-SHA256 by mbedTLS), counted by callgrind: what a flood of forged datagrams costs.
# usage: scripts/count-link-instructions.sh [PATH/TO/link_probe] [N]
set -euo pipefail
probe=${1:-build-release/bin/link_probe}
n=${2:-5000}
command -v valgrind >/dev/null || { echo "error: valgrind not installed (scripts/install-deps.sh)" >&2; exit 1; }
[ -x "$probe" ] || { echo "error: $probe not built (make bench builds it)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# shellcheck source=callgrind-count.sh
. "$(dirname "$0")/callgrind-count.sh"
echo "instructions per datagram admitted or refused (callgrind, x86-64 host, $n each):"
for mode in accept bad-tag replayed garbage reflected old-session; do
  printf "  %-12s %8s\n" "$mode" "$(callgrind_per_call "$probe" 'swiftlet::bench::measure_*' "$mode" "$n" "$out")"
done
