#!/usr/bin/env bash
# The merge job of Table I on Slurm: joins the N shard directories of the
# array (table1.sbatch) into OUT/table1, the files an unsharded
# `actsee benchmark` writes. submit-table1 submits it with
# --dependency=afterok on the array, so it runs once every task succeeded.
#   sbatch scripts/slurm/table1-merge.sbatch JOB_FILE
#SBATCH --job-name=actsee-table1-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:20:00
set -euo pipefail
me=table1-merge.sbatch
job_file="${1:-}"
[[ -n "$job_file" && -r "$job_file" ]] || { echo "$me: usage: $me JOB_FILE (written by submit-table1)" >&2; exit 2; }
# shellcheck source=/dev/null
source "$job_file"
cd "$SUBMIT_DIR"
# Every shard by name: a missing one is refused by the merge, never skipped.
dirs=()
for (( i = 0; i < SHARDS; ++i )); do dirs+=("$OUT/shards/$(printf 'shard-%04d' "$i")"); done
exec "$ACTSEE" benchmark merge --out "$OUT/table1" "${dirs[@]}"
