#!/usr/bin/env bash
# Checks that two ctrlbench builds give the same results, bit for bit (issue 23: "Every result is
# bit-identical to main before the move"). Build the commit before a change and the one after
# it, then
#
#   scripts/check-identical.sh BEFORE_CTRLBENCH AFTER_CTRLBENCH
#
# With each binary, in one temporary directory that is removed on exit, it
#   1. runs the built-in suites li2014, nanopositioner and nanopositioner_hand (--no-timing;
#      li2014 at its shortened lengths unless FULL=1, see the costs below);
#   2. runs the Monte Carlo suite: SUITES_DIR/nanopositioner.json with the uncertainty block
#      of scripts/nanopositioner-mc.sh, built here with the same jq program (same draws, seed
#      7, MC_SAMPLES samples, default 200 as there; --no-timing, which that script does not
#      pass, leaves out only the timing phase);
#   3. tunes SUITES_DIR/nanopositioner_hand.json exactly as scripts/retune.sh does (same
#      command, the suite's own budget of 400: 45 s a binary on the idle machine by README, 2-3
#      minutes under load, so no smaller budget by default; TUNE_BUDGET=N tunes a copy of the
#      suite whose tuning.budget jq sets to N, for a quicker and weaker check);
#   4. runs li2014 and a 20-sample Monte Carlo suite (the one of step 2 with fewer samples) as 3
#      shards each (`run --shard I/3`) and merges each with `ctrlbench merge` (shards of one
#      binary, merged by that binary: merge refuses shards of another build);
# and compares each output of BEFORE with AFTER's after normalising both (normalise_report
# and normalise_tuned below: `jq -S`, and only the fields that differ between two runs of one
# binary removed). Prints the wall time of every step and one line per output; exits 0 when
# every output is identical, 1 when one differs (each difference with the first 40 lines of
# the diff of the normalised outputs), 2 on a usage error or a run that fails.
#
# Environment: THREADS (default 2) simulation threads of every run (the results do not depend
# on it, but both binaries get the same); SUITES_DIR (default: this repository's suites/),
# where nanopositioner.json and nanopositioner_hand.json are read, the same files for both
# binaries (the built-in suites are the ones each binary embeds); MC_SAMPLES (default 200);
# TUNE_BUDGET (default: the suite's, 400); FULL=1 runs li2014 at the paper's full lengths
# (--full) in steps 1 and 4. Needs jq.
#
# Costs, measured in three runs on a 2-core machine busy with other builds (load 5 to 11),
# THREADS=2, for each binary: li2014 10-46 s (3.9e8 steps; --full is 4.7e9, 12 times as many,
# hence only with FULL=1), nanopositioner and nanopositioner_hand 1 s each, the 200-sample
# Monte Carlo 44-105 s (so all 200 are kept), the tune 112-200 s, li2014 in shards 24-46 s,
# the 20-sample Monte Carlo in shards 7-15 s; the whole check 7.6 to 13.6 minutes for both
# binaries.
set -euo pipefail

usage() { echo "usage: $0 BEFORE_CTRLBENCH AFTER_CTRLBENCH (two ctrlbench executables)" >&2; exit 2; }
[ $# -eq 2 ] || usage
command -v jq >/dev/null || { echo "check-identical.sh: needs jq (apt-get install jq)" >&2; exit 2; }
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
declare -A bin
for side in before after; do
  path=$1
  shift
  if [ ! -f "$path" ] || [ ! -x "$path" ]; then
    echo "check-identical.sh: $side: $path is not an executable file" >&2
    exit 2
  fi
  bin[$side]=$(cd "$(dirname "$path")" && pwd)/$(basename "$path")  # absolute: the runs cd
done
suites_dir=${SUITES_DIR:-$root/suites}
for f in nanopositioner.json nanopositioner_hand.json; do
  [ -f "$suites_dir/$f" ] || { echo "check-identical.sh: no $f in $suites_dir (SUITES_DIR)" >&2; exit 2; }
done
suites_dir=$(cd "$suites_dir" && pwd)  # absolute: the runs cd
threads=${THREADS:-2}
mc_samples=${MC_SAMPLES:-200}
shard_samples=20
shards=3
full=()
[ "${FULL:-0}" = 1 ] && full=(--full)

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Every command runs in $tmp and names its files relatively: a report records the suite file
# it ran (suite.as_run.source), which is then the same short name for both binaries.
cd "$tmp"
mkdir before after

# The Monte Carlo suite exactly as scripts/nanopositioner-mc.sh builds it; N samples.
mc_suite() {
  jq --argjson n "$1" '.name = "nanopositioner_mc"
    | .uncertainty = {samples: $n, seed: 7,
                      plant: {a0: {normal_rel: 0.05}, k: {uniform_rel: [0.9, 1.1]},
                              alpha: {uniform_rel: [0.8, 1.2]}}}' \
    "$suites_dir/nanopositioner.json"
}
mc_suite "$mc_samples" > nanopositioner_mc.json
mc_suite "$shard_samples" > nanopositioner_mc_small.json
# The suite tuned: retune.sh's own file, or a copy with the budget TUNE_BUDGET.
tune_suite=$suites_dir/nanopositioner_hand.json
if [ -n "${TUNE_BUDGET:-}" ]; then
  jq --argjson b "$TUNE_BUDGET" '.tuning.budget = $b' "$tune_suite" > nanopositioner_hand_budget.json
  tune_suite=$tmp/nanopositioner_hand_budget.json
fi

# What two runs of one binary do not share, and so is not a result. Found by running the runs
# and the tune of this script twice with one binary and diffing the outputs after `jq -S .`:
# only context.date, runs[].sim.wall_s and controllers[].tuning.wall_s differed (the merged
# reports, then, compared identical after this normalisation). The rest of the context
# differs between two builds by construction. Nothing else is removed: every metric, sample,
# drawn parameter, aggregate, win rate, status, parameter, frequency response, tuning record
# (its best, its initial point, its best-so-far curve) and the suite as run stay in.
normalise_report() {
  # context: when, where and by which build (date, host, cpu, cores, compiler, flags,
  #   build_type, ctrlbench_version, git_sha; a merge adds hosts and merged_shards).
  # runs[].sim.wall_s: the seconds a case's simulation took (sim.steps stays).
  # runs[].timing: the per-step timing phase, measured time; --no-timing writes none, so this
  #   only keeps a timing block from being compared should one appear.
  jq -S 'del(.context) | del(.runs[].sim.wall_s) | del(.runs[].timing)' "$1"
}
normalise_tuned() {
  # controllers[].tuning.wall_s: the seconds each controller's tuning took. The tuning
  #   record's threads stays: both binaries are given THREADS.
  jq -S 'del(.controllers[].tuning.wall_s)' "$1"
}

now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
t_start=$(now)

# side SIDE LABEL COMMAND [ARGS...]: runs COMMAND BINARY OUTDIR [ARGS...] with SIDE's binary
# and output directory, its output in SIDE/LABEL.log, and prints its wall time. A command that
# fails ends the check (exit 2) with its output, except tune's exit 1 (a controller without a
# feasible candidate, the suite still written), which is recorded in SIDE/LABEL.status and
# compared.
side() {
  local s=$1 label=$2 command=$3 t0 status
  shift 3
  t0=$(now)
  # In a subshell with its own set -e, so that the first failing command of a step ends it
  # (a function whose status is tested, as in `f || status=$?`, runs without errexit).
  set +e
  (set -e; "$command" "${bin[$s]}" "$s" "$@") > "$s/$label.log" 2>&1
  status=$?
  set -e
  printf '  %-25s %-6s %7s s\n' "$label" "$s" "$(seconds "$t0" "$(now)")"
  echo "$status" > "$s/$label.status"
  if [ "$status" -ne 0 ] && ! { [ "$status" -eq 1 ] && [ "$label" = tune ]; }; then
    echo "check-identical.sh: $label with $s (${bin[$s]}) failed, exit $status:" >&2
    tail -n 20 "$s/$label.log" >&2
    exit 2
  fi
}
each() { local s; for s in before after; do side "$s" "$@"; done; }  # each LABEL COMMAND...

differences=0
# same LABEL FILE KIND WHAT: compares before/FILE and after/FILE normalised as KIND (report or
# tuned); WHAT counts what the output holds, for the line printed.
same() {
  local label=$1 file=$2 kind=$3 what=$4 s big status_before status_after
  for s in before after; do
    # An output without runs (or a tuned suite without controllers) would compare equal to
    # another empty one and check nothing.
    if ! jq -e 'if has("schema") then (.runs | length) > 0 else (.controllers | length) > 0 end' \
      "$s/$file" > /dev/null; then
      echo "check-identical.sh: $s/$file has no runs or controllers to compare" >&2
      exit 2
    fi
    "normalise_$kind" "$s/$file" > "$s/$file.normalised"
    # jq reads numbers as doubles: exact for what ctrlbench writes (doubles, small integers),
    # but two integers beyond 2^53 could read as one. None is expected; refuse rather than pass.
    big=$(jq '[.. | numbers | select(. == floor and fabs > 9007199254740992)] | length' "$s/$file")
    if [ "$big" != 0 ]; then
      echo "check-identical.sh: $s/$file holds integers beyond 2^53, which jq cannot compare exactly" >&2
      exit 2
    fi
  done
  status_before=$(cat "before/$label.status")
  status_after=$(cat "after/$label.status")
  if [ "$status_before" != "$status_after" ]; then
    echo "DIFFERENT: $label: exit status $status_before before, $status_after after"
    differences=$((differences + 1))
  fi
  if cmp -s "before/$file.normalised" "after/$file.normalised"; then
    echo "identical: $label ($what)"
  else
    echo "DIFFERENT: $label ($file, normalised; first lines of the diff):"
    diff -u --label "before/$file" --label "after/$file" "before/$file.normalised" "after/$file.normalised" |
      head -n 40 || true
    differences=$((differences + 1))
  fi
}
runs_of() { jq '.runs | length' "before/$1"; }

# The commands of the steps, each called as COMMAND BINARY OUTDIR [ARGS...].
run() {  # run BINARY SUITE [OPTIONS...]: every suite run of the check
  local ctrlbench=$1
  shift
  "$ctrlbench" run "$@" --no-timing --threads "$threads"
}
run_builtin() {  # BINARY OUTDIR NAME: the built-in suite NAME into OUTDIR/NAME.json
  local opts=()
  [ "$3" = li2014 ] && opts=("${full[@]}")
  run "$1" "$3" "${opts[@]}" -o "$2/$3.json"
}
run_mc() { run "$1" nanopositioner_mc.json -o "$2/nanopositioner_mc.json"; }
tune_hand() {  # BINARY OUTDIR: scripts/retune.sh's command, into OUTDIR/tuned.json
  "$1" tune "$tune_suite" --name nanopositioner --threads "$threads" -o "$2/tuned.json"
}
shard_and_merge() {  # BINARY OUTDIR SUITE NAME [RUN OPTIONS...]: shards of SUITE into OUTDIR/NAME-merged.json
  local ctrlbench=$1 out=$2 suite=$3 name=$4 i files=()
  shift 4
  for ((i = 0; i < shards; i++)); do
    files+=("$out/$name-shard-$i-of-$shards.json")
    run "$ctrlbench" "$suite" "$@" --shard "$i/$shards" -o "${files[i]}"
  done
  "$ctrlbench" merge "${files[@]}" -o "$out/$name-merged.json"
}

echo "1. built-in suites (wall time of each run)"
for suite in li2014 nanopositioner nanopositioner_hand; do
  each "$suite" run_builtin "$suite"
  same "$suite" "$suite.json" report "$(runs_of "$suite.json") runs"
done

echo "2. the Monte Carlo suite, $mc_samples samples"
each nanopositioner_mc run_mc
same nanopositioner_mc nanopositioner_mc.json report \
  "$(runs_of nanopositioner_mc.json) runs of $mc_samples samples, $(jq '.pairs | length' before/nanopositioner_mc.json) pairs"

echo "3. tune, as scripts/retune.sh${TUNE_BUDGET:+, budget $TUNE_BUDGET}"
each tune tune_hand
same tune tuned.json tuned \
  "$(jq -r '[.controllers[] | .tuning | select(.)] | "\(length) controllers tuned, budget \(map(.budget) | unique | join(", "))"' \
    before/tuned.json)"

echo "4. shards and merge, $shards shards"
each li2014-shards shard_and_merge li2014 li2014 "${full[@]}"
same li2014-shards li2014-merged.json report "$(runs_of li2014-merged.json) runs merged"
each nanopositioner_mc-shards shard_and_merge nanopositioner_mc_small.json nanopositioner_mc_small
same nanopositioner_mc-shards nanopositioner_mc_small-merged.json report \
  "$(runs_of nanopositioner_mc_small-merged.json) runs of $shard_samples samples merged"

echo "total wall time: $(seconds "$t_start" "$(now)") s"
if [ "$differences" -gt 0 ]; then
  echo "check-identical.sh: $differences output(s) differ" >&2
  exit 1
fi
