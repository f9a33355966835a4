#!/usr/bin/env bash
# One array task of Table I on Slurm: shard I of N of `actsee benchmark`
# (docs/scaling.md). scripts/slurm/submit-table1 writes the job file it
# reads and submits this script as a job array, then the merge after it.
#   sbatch --array=0-(N-1) scripts/slurm/table1.sbatch JOB_FILE
# The job file fixes N and the array's first task id (0 or 1), so a task
# rerun alone (`sbatch --array=17 ...`) still runs that task's shard.
#SBATCH --job-name=actsee-table1
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
set -euo pipefail
me=table1.sbatch
job_file="${1:-}"
[[ -n "$job_file" && -r "$job_file" ]] || { echo "$me: usage: $me JOB_FILE (written by submit-table1)" >&2; exit 2; }
# shellcheck source=/dev/null
source "$job_file"
[[ -n "${SLURM_ARRAY_TASK_ID:-}" ]] ||
  { echo "$me: SLURM_ARRAY_TASK_ID is not set: submit as a job array (submit-table1)" >&2; exit 2; }
[[ "$SLURM_ARRAY_TASK_ID" =~ ^[0-9]+$ ]] ||
  { echo "$me: SLURM_ARRAY_TASK_ID '$SLURM_ARRAY_TASK_ID' is not a task id" >&2; exit 1; }
# --shard is 0-based (as datagen's); the array's task ids start at ARRAY_BASE (0 or 1).
shard=$(( 10#$SLURM_ARRAY_TASK_ID - ARRAY_BASE ))
if (( shard < 0 || shard >= SHARDS )); then
  echo "$me: $job_file: task id $SLURM_ARRAY_TASK_ID is outside the array $ARRAY_BASE-$(( ARRAY_BASE + SHARDS - 1 ))" \
       "of $SHARDS shards" >&2
  exit 1
fi
cd "$SUBMIT_DIR"
mkdir -p "$OUT/shards"
exec "$ACTSEE" benchmark "${BENCHMARK_ARGS[@]}" --shard "$shard/$SHARDS" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$OUT/shards/$(printf 'shard-%04d' "$shard")"
