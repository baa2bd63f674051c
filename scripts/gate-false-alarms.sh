#!/usr/bin/env bash
# The Monte Carlo gate measured on itself (docs/monte-carlo.md): PAIRS (default 10) pairs of
# runs of one build of suites/nanopositioner.json with SAMPLES (default 50) drawn plants each,
# every run with its own uncertainty seed (the draws of scripts/nanopositioner-mc.sh), compared
# with `compare --only accuracy`. Pair p compares the runs of seeds 1000 + p and 1001 + p, so
# PAIRS + 1 runs make PAIRS pairs (neighbouring pairs share a run). Counts the alarms (there should be none), then plants a 5 %
# degradation of PLANTED's (default pid) scan RMS on the 50 Hz scan in each pair's second
# report and counts the pairs that catch it (the power). Needs jq. Runs on THREADS (default 2).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ctrlbench=${BUILD_DIR:-$root/build}/bench/ctrlbench
pairs=${PAIRS:-10}
samples=${SAMPLES:-50}
planted=${PLANTED:-pid}
case $pairs$samples in *[!0-9]*) echo "gate-false-alarms.sh: PAIRS and SAMPLES are counts" >&2; exit 2 ;; esac
case $planted in *[!a-z0-9_]*|"") echo "gate-false-alarms.sh: PLANTED is a controller's name" >&2; exit 2 ;; esac
command -v jq >/dev/null || { echo "gate-false-alarms.sh: needs jq (apt-get install jq)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

run_seed() {  # $1: the uncertainty seed; writes $tmp/$1.json
  jq --argjson n "$samples" --argjson seed "$1" '.name = "nanopositioner_mc"
    | .uncertainty = {samples: $n, seed: $seed,
                      plant: {a0: {normal_rel: 0.05}, k: {uniform_rel: [0.9, 1.1]},
                              alpha: {uniform_rel: [0.8, 1.2]}}}' \
    "$root/suites/nanopositioner.json" > "$tmp/suite_$1.json"
  "$ctrlbench" run "$tmp/suite_$1.json" --threads "${THREADS:-2}" -o "$tmp/$1.json" > /dev/null 2> "$tmp/run.log" ||
    { tail -5 "$tmp/run.log" >&2; exit 1; }
}

alarms=0 caught=0 lines=0
run_seed 1000
for ((p = 0; p < pairs; ++p)); do
  a=$((1000 + p)) b=$((1001 + p))
  run_seed "$b"
  "$ctrlbench" compare "$tmp/$a.json" "$tmp/$b.json" --only accuracy --format json > "$tmp/c.json" || true
  n=$(jq '[.changes[] | select(.verdict == "regressed")] | length' "$tmp/c.json")
  lines=$((lines + $(jq '.changes | length' "$tmp/c.json")))
  alarms=$((alarms + $(jq '.regressed | if . then 1 else 0 end' "$tmp/c.json")))
  jq --arg c "$planted" '(.runs[] | select((.id | startswith($c + "/")) and (.id | contains("/scan_80um_50hz/")))
      | .samples.metrics.scan_rmse_m) |= map(if . == null then null else . * 1.05 end)' \
    "$tmp/$b.json" > "$tmp/planted.json"
  "$ctrlbench" compare "$tmp/$a.json" "$tmp/planted.json" --only accuracy --format json > "$tmp/c.json" || true
  hit=$(jq --arg c "$planted" '[.changes[] | select(.metric == "scan_rmse_m" and .verdict == "regressed"
      and (.id | startswith($c + "/")) and (.id | contains("/scan_80um_50hz/")))] | length' "$tmp/c.json")
  caught=$((caught + (hit > 0 ? 1 : 0)))
  echo "pair $((p + 1))/$pairs (seeds $a, $b): $n regression line(s); planted 5 % caught in $hit run(s)"
done
echo "samples $samples: $alarms of $pairs compares alarmed ($lines change line(s) in all);" \
     "the planted 5 % degradation of $planted's 50 Hz scan RMS was caught in $caught of $pairs"
