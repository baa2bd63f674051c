#!/usr/bin/env bash
# Installs what is missing, configures and builds ctrlbench into BUILD_DIR (default: build).
# Extra arguments go to the CMake configure step, e.g. -DCTRLBENCH_SANITIZE=ON.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"
# ccache, where installed, makes rebuilds of unchanged files (a second clone, a CI rerun) free.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build_dir" -DCTRLBENCH_WERROR=ON "${launcher[@]}" "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
