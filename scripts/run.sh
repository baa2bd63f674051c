#!/usr/bin/env bash
# Builds ctrlbench (installing what is missing) and runs the default job; arguments are
# passed to it. For now the default job is the demo: the open-loop hysteresis loop of the
# paper's Figure 1 on the li2014 plant.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/scripts/build.sh"
cd "$root"
exec "$build_dir/bench/ctrlbench" demo "$@"
