#!/usr/bin/env bash
# Rewrites suites/nanopositioner.json, the nanopositioner scenario with tuned gains, from
# suites/nanopositioner_hand.json (the same scenario with the hand-derived gains of
# docs/nanopositioner.md and the tuning block): every controller tuned by ctrlbench tune with
# the same algorithm, seed, budget, cost and constraints. The tuned parameters are the same
# whatever THREADS is; the records' wall times are not. Commit the result with the change
# that causes it, and refresh the tables of docs/tuning.md and docs/nanopositioner.md.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/scripts/build.sh"
"$build_dir/bench/ctrlbench" tune "$root/suites/nanopositioner_hand.json" --name nanopositioner \
  --threads "${THREADS:-2}" -o "$root/suites/nanopositioner.json"
