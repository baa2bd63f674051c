#!/usr/bin/env bash
# Installs what is missing (build packages and the tools some tests drive), builds ctrlbench and
# runs every test through ctest. A skipped test is named in a banner at the end.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
"$root/scripts/setup.sh" --test-tools
BUILD_DIR=$build_dir "$root/scripts/build.sh" "$@"
log="$build_dir/ctest.log"
status=0
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" 2>&1 | tee "$log" || status=$?
skipped=$(grep -E '\(Skipped\)$' "$log" | sed -E 's/^[[:space:]]*[0-9]+ - //; s/[[:space:]]*\(Skipped\)//' || true)
if [ -n "$skipped" ]; then
  echo
  echo "================================================================"
  echo "SKIPPED, neither passed nor failed:"
  echo "$skipped" | sed 's/^/  /'
  echo "Why: ctest --test-dir $build_dir -R NAME -V. Most need a tool that"
  echo "scripts/setup.sh --test-tools installs (as root); some need a non-root user."
  echo "================================================================"
fi
exit "$status"
