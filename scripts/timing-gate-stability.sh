#!/usr/bin/env bash
# A benchmark of the timing gate, not a test: runs the quick suite once as the baseline, then
# N more times (default 20) with the same binary, and counts the reruns whose
# `ctrlbench compare --only timing` raises an alarm. A gate worth having raises none, or
# almost none, on the same binary.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
reruns=${1:-20}
BUILD_DIR=$build_dir "$root/scripts/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
exe=$build_dir/bench/ctrlbench
"$exe" run ci_quick -o "$work/base.json" > /dev/null 2>&1
alarms=0
for i in $(seq 1 "$reruns"); do
  "$exe" run ci_quick -o "$work/run$i.json" > /dev/null 2>&1
  if ! "$exe" compare "$work/base.json" "$work/run$i.json" --only timing > "$work/cmp$i.txt"; then
    alarms=$((alarms + 1))
    echo "rerun $i: alarm"
    grep regressed "$work/cmp$i.txt" || true
  fi
done
echo "$alarms of $reruns reruns of the same binary raised a timing alarm"
