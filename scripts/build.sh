#!/usr/bin/env bash
# Installs what is missing, configures and builds ctrlbench into BUILD_DIR (default: build).
# Extra arguments go to the CMake configure step, e.g. -DCTRLBENCH_SANITIZE=ON.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"
. "$root/scripts/ccache-launcher.sh" "$root"
cmake -S "$root" -B "$build_dir" -DCTRLBENCH_WERROR=ON "${launcher[@]}" "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
