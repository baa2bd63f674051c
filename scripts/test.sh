#!/usr/bin/env bash
# Builds ctrlbench (installing what is missing) and runs every test through ctest.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/scripts/build.sh" "$@"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
