#!/usr/bin/env bash
# Merges the shards of a ctrlbench.sbatch job array into one report (docs/cluster.md).
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUTDIR N REPORT
#
# Reads OUTDIR/shard-0-of-N.json ... OUTDIR/shard-(N-1)-of-N.json and writes REPORT, the
# report one process would have written; a missing, duplicate or foreign shard fails the job
# and writes nothing. CTRLBENCH names the binary (default: ctrlbench on PATH).
#SBATCH --job-name=ctrlbench-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

if [ $# -ne 3 ]; then
  echo "usage: sbatch --dependency=afterok:JOB merge.sbatch OUTDIR N REPORT" >&2
  exit 2
fi
outdir=$1
count=$2
report=$3
case $count in
  '' | *[!0-9]* | 0*) echo "merge.sbatch: N must be a positive integer, got '$count'" >&2; exit 2 ;;
esac

shards=()
for ((i = 0; i < count; i++)); do shards+=("$outdir/shard-$i-of-$count.json"); done
exec "${CTRLBENCH:-ctrlbench}" merge "${shards[@]}" -o "$report"
