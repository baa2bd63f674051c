# What the recipe tests share: sourced, not run. Arguments of the tests: CTRLBENCH SAME_RESULTS
# SOURCE_DIR. Sets ctrlbench, same_results, src, suite, work (a fresh temporary directory,
# removed on exit) and shards (the shard count).

ctrlbench=$1
same_results=$2
src=$3
suite=$src/tests/slurm/recipe_suite.json
shards=4
work=$(mktemp -d)

skip() {
  echo "SKIPPED: $*"
  exit 77
}

# The single-process report to compare with, and the balance the shards should have.
recipe_single_run() {
  "$ctrlbench" run "$suite" --threads 2 -o "$work/single.json" >"$work/single.txt"
  "$ctrlbench" run "$suite" --list-shards "$shards"
}

# The merged report has every run of the single one, bit for bit, each timed on this host.
recipe_check_merged() {
  "$same_results" "$work/single.json" "$work/merged.json"
  grep -q '"merged_shards": '"$shards" "$work/merged.json" || { echo "merged report does not say $shards shards"; return 1; }
  local host
  host=$(hostname)
  grep -q '"host": "'"$host"'"' "$work/merged.json" || { echo "merged report does not name the host $host"; return 1; }
}
