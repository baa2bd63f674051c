#!/usr/bin/env bash
# Rewrites reports/baselines/ci_quick.json, the baseline of the CI accuracy gate, from the
# current build. Run it when a change of accuracy is intended, and commit the result with
# the change that causes it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/scripts/build.sh"
"$build_dir/bench/ctrlbench" run ci_quick -o "$root/reports/baselines/ci_quick.json"
