#!/usr/bin/env bash
# Builds ctrlbench (installing what is missing) and runs the default job: the built-in suite
# li2014 (the paper's Section 4, four controllers), writing reports/latest.json and printing
# the summary tables. Arguments go to `ctrlbench run`, e.g. --threads 1, --full, a suite file.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/scripts/build.sh"
cd "$root"
exec "$build_dir/bench/ctrlbench" run "$@"
