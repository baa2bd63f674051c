#!/usr/bin/env bash
# The Monte Carlo figures of docs/monte-carlo.md: suites/nanopositioner.json (the tuned gains,
# its seeds and cases) with an uncertainty block of SAMPLES (default 200) samples, run on THREADS
# (default 2) threads into OUT (default reports/nanopositioner_mc.json). Prints the wall time,
# each controller's scan RMS on the 50 Hz scan as mean and 95 % interval with its failure rate,
# and the win rates between the controllers there. Needs jq (Debian: apt-get install jq).
#
# The draws are those of the cluster figures of docs/cluster.md: a0 = omega^2 normal with
# 5 % sigma, the piezo gain k uniform within 10 %, the hysteresis (Bouc-Wen alpha) uniform
# within 20 %.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
samples=${SAMPLES:-200}
out=${OUT:-$root/reports/nanopositioner_mc.json}
command -v jq >/dev/null || { echo "nanopositioner-mc.sh: needs jq (apt-get install jq)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
jq --argjson n "$samples" '.name = "nanopositioner_mc"
  | .uncertainty = {samples: $n, seed: 7,
                    plant: {a0: {normal_rel: 0.05}, k: {uniform_rel: [0.9, 1.1]},
                            alpha: {uniform_rel: [0.8, 1.2]}}}' \
  "$root/suites/nanopositioner.json" > "$tmp/suite.json"
start=$(date +%s.%N)
"$build_dir/bench/ctrlbench" run "$tmp/suite.json" --threads "${THREADS:-2}" -o "$out" > "$tmp/run.log"
end=$(date +%s.%N)
echo "wall time: $(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }') s for $samples samples of every case, ${THREADS:-2} threads"
echo "scan RMS at 50 Hz (nm): mean [95 % interval of the mean], failures"
jq -r '.runs[] | select(.reference == "scan_80um_50hz" or (.id | contains("/scan_80um_50hz")))
  | .samples.aggregates.scan_rmse_m as $a
  | "\(.id)  \($a.mean * 1e9 * 1000 | round / 1000) [\($a.mean_ci95[0] * 1e9 * 1000 | round / 1000), \($a.mean_ci95[1] * 1e9 * 1000 | round / 1000)]  fail \(.samples.failure_rate * 100) %"' "$out"
echo "win rates in scan RMS at 50 Hz (a beats b, b beats a, ties; of n pairs, of which decided by a failure):"
jq -r '.pairs[] | select(.a | contains("/scan_80um_50hz")) | .metrics.scan_rmse_m as $m
  | "\(.a) vs \(.b | split("/")[0]): \($m.a_wins) / \($m.b_wins) / \($m.ties) of \($m.n_pairs // $m.n) (\($m.decided_by_missing // 0) by a failure)"' "$out"
