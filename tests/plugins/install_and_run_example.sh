#!/usr/bin/env bash
# Installs the built ctrlbench to a temporary prefix, builds examples/plugin against it as an
# out-of-tree project, and runs the example suite with the plugin: every case must be ok
# with finite metrics.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/ctrlbench/ctrlbench-config.cmake"
test -f "$work/prefix/lib/cmake/ctrlbench/ctrlbench-config-version.cmake"
test -f "$work/prefix/include/ctrlbench/framework/plugin.hpp"

cmake -S "$source_dir/examples/plugin" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"

"$work/prefix/bin/ctrlbench" run "$source_dir/examples/plugin/suite.json" \
  --plugin "$work/build/libsuper_twisting.so" -o "$work/report.json" > "$work/run.log" 2>&1 || {
  cat "$work/run.log"
  exit 1
}
cat "$work/run.log"
runs=$(grep -c '"id": ' "$work/report.json")
ok=$(grep -c '"status": "ok"' "$work/report.json")
plugin_runs=$(grep -c '"id": "super_twisting/' "$work/report.json")
echo "runs $runs, ok $ok, of the plugin $plugin_runs"
test "$runs" -eq 4 && test "$ok" -eq 4 && test "$plugin_runs" -eq 2
if grep -q '"rmse_m": null' "$work/report.json"; then
  echo "a run has no RMSE" >&2
  exit 1
fi
"$work/prefix/bin/ctrlbench" list controllers --plugin "$work/build/libsuper_twisting.so" | grep "super_twisting.*libsuper_twisting.so" > /dev/null
# Without a build type of its own the project gets the SDK's Release (cmake/ctrlbench-config.cmake.in),
# and the report says the plugin's step() was optimised.
mkdir "$work/no_build_type"
cp "$source_dir/examples/plugin/super_twisting.cpp" "$work/no_build_type/"
sed '/^if(NOT CMAKE_BUILD_TYPE)/,/^endif()/d' "$source_dir/examples/plugin/CMakeLists.txt" > "$work/no_build_type/CMakeLists.txt"
! grep -q CMAKE_BUILD_TYPE "$work/no_build_type/CMakeLists.txt"
cmake -S "$work/no_build_type" -B "$work/build2" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure2.log"
grep -q "ctrlbench: no CMAKE_BUILD_TYPE set; using Release" "$work/configure2.log"
cmake --build "$work/build2" > "$work/build2.log"
"$work/prefix/bin/ctrlbench" run "$source_dir/examples/plugin/suite.json" --filter '^super_twisting/' \
  --plugin "$work/build2/libsuper_twisting.so" -o "$work/report2.json" > "$work/run2.log" 2>&1 || {
  cat "$work/run2.log"
  exit 1
}
optimized=$(grep -c '"controller_optimized": true' "$work/report2.json")
echo "plugin built without a build type: $optimized run(s) timed as optimised"
test "$optimized" -eq 2
# The installed microbenchmarks load the plugin too, and say so in --help (where they are built:
# the sanitizer build turns them off).
if [ -e "$build_dir/bench/ctrlbench_microbench" ]; then
  "$work/prefix/bin/ctrlbench_microbench" --help | grep -- "--plugin PATH" > /dev/null  # not -q: grep must read it all, or the writer dies of SIGPIPE (141) under pipefail
  "$work/prefix/bin/ctrlbench_microbench" --plugin "$work/build/libsuper_twisting.so" \
    --benchmark_filter='BM_ControllerStep/super_twisting$' --benchmark_min_time=0.01 > "$work/micro.log" 2>&1 || {
    cat "$work/micro.log"
    exit 1
  }
  grep -q "BM_ControllerStep/super_twisting" "$work/micro.log"
else
  echo "microbenchmarks not built (CTRLBENCH_BUILD_BENCHMARKS=OFF): not checked"
fi
echo "installed package, example plugin: ok"
