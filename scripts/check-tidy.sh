#!/usr/bin/env bash
# clang-tidy (Debian's 14, the checks in .clang-tidy) over every host translation unit of a
# configured build (default build/, which `make build` makes) and the project's own headers.
# Exits 1 on any finding. Takes about 5 minutes on 2 cores: the ground's Boost.Beast files
# dominate. Usage: scripts/check-tidy.sh [BUILD_DIR] [FILE_REGEX]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build}
files=${2:-"^$root/(core|ports|sim|ground|tools|firmware)/"}
runner=$(command -v run-clang-tidy-14 || command -v run-clang-tidy || true)
[ -n "$runner" ] || { echo "check-tidy: run-clang-tidy missing (make deps installs clang-tidy)" >&2; exit 2; }
[ -f "$build/compile_commands.json" ] || { echo "check-tidy: no $build/compile_commands.json (run make build first)" >&2; exit 2; }
log=$(mktemp)
db=$(mktemp -d)
trap 'rm -rf "$log" "$db"' EXIT
# The build's compile commands without GCC's precompiled headers (clang cannot read a .gch;
# and without the forced include every file must include what it uses).
python3 - "$build/compile_commands.json" "$db/compile_commands.json" <<'PY'
import json, re, sys
entries = json.load(open(sys.argv[1]))
for e in entries:
    e["command"] = re.sub(r" -Winvalid-pch| -include \S*cmake_pch\.hxx", "", e["command"])
json.dump(entries, open(sys.argv[2], "w"))
PY
# GCC's warning flags clang does not know are not findings; headers under /usr are not ours.
if ! "$runner" -p "$db" -j "$(nproc)" -quiet -extra-arg=-Wno-unknown-warning-option \
     -header-filter="^$root/(core|ports|sim|ground|tools|firmware)/" "$files" >"$log" 2>&1; then
  sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -E 'error:|warning:' | sort -u >&2 || cat "$log" >&2
  echo "check-tidy: findings above (or clang-tidy failed)" >&2
  exit 1
fi
echo "check-tidy: $(grep -c '"file"' "$build/compile_commands.json") translation units, no findings"
