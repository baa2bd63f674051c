#!/usr/bin/env bash
# The GNU parallel recipe of docs/cluster.md: 4 shards as 4 local jobs, 2 at a time, then merge,
# give the report of one process, bit for bit in results. Skipped (exit 77) where GNU parallel
# is missing (scripts/setup.sh --test-tools installs it).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/recipe_common.sh"
trap 'rm -rf "$work"' EXIT
command -v parallel >/dev/null || skip "GNU parallel is missing (Debian parallel; scripts/setup.sh --test-tools installs it)"

recipe_single_run
mkdir -p "$work/shards"
# The line of docs/cluster.md; -q keeps every argument as it is (no shell in between).
parallel -q --will-cite --jobs 2 --halt now,fail=1 "$ctrlbench" run "$suite" --shard {}/"$shards" --threads 1 \
  -o "$work/shards/shard-{}-of-$shards.json" ::: $(seq 0 $((shards - 1))) </dev/null >"$work/parallel.txt"
"$ctrlbench" merge "$work"/shards/shard-{0,1,2,3}-of-"$shards".json -o "$work/merged.json"
recipe_check_merged
echo "PASS: $shards shards through GNU parallel merged equal one process"
