#!/usr/bin/env bash
# scripts/slurm without a cluster: the array script's body run
# for every SLURM_ARRAY_TASK_ID of a tiny Table I, arrays starting at 0 and
# at 1 (--shard is 0-based, as datagen's), then the merge job, give table1.json (and every other file but the
# wall-clock timing) byte for byte as the unsharded run; a task id outside
# the array is one line, exit 1; submit-table1 through a stand-in sbatch
# sizes the array and chains the merge with --dependency=afterok; a merge
# with a shard missing is refused.
#   slurm_table1_test.sh ACTSEE SOURCE_DIR WORK_DIR
set -euo pipefail
actsee="$1" src="$2" work="$3"
slurm="$src/scripts/slurm"
rm -rf "$work"; mkdir -p "$work/scenes"
cd "$work"
cp "$src/scenarios/examples/two_occluders.yaml" "$src/scenarios/examples/no_target.yaml" scenes/
args=(--table builtin:synthetic --scenarios scenes --runs 3 --seed 5 --trials 10 --random-scenes 2)
failures=0
check() {  # what condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; failures=$(( failures + 1 )); fi
}
same_files() {  # merged_dir: every file of the unsharded run, timing and provenance aside
  local n=0 f
  for f in full/*; do
    case "$(basename "$f")" in table1_timing.csv|provenance.json) continue ;; esac
    cmp -s "$f" "$1/$(basename "$f")" || { echo "  differs: $(basename "$f")"; return 1; }
    n=$(( n + 1 ))
  done
  (( n >= 6 ))
}

"$actsee" benchmark "${args[@]}" --threads 2 --out full > /dev/null

for base in 0 1; do
  w="array-base-$base"
  "$slurm/submit-table1" --no-submit --shards 3 --base "$base" --out "$w" --actsee "$actsee" -- "${args[@]}" \
    > "$w.submit.txt"
  check "base $base: the printed array is $base-$(( base + 2 ))" grep -q -- "--array=$base-$(( base + 2 ))" "$w.submit.txt"
  for (( t = base; t < base + 3; ++t )); do
    SLURM_ARRAY_TASK_ID=$t SLURM_ARRAY_TASK_MIN=$base SLURM_CPUS_PER_TASK=1 bash "$slurm/table1.sbatch" "$w/job.sh" \
      > /dev/null
  done
  check "base $base: task $base ran shard 0" test -f "$w/shards/shard-0000/shard.json"
  bash "$slurm/table1-merge.sbatch" "$w/job.sh" > /dev/null
  check "base $base: merged table1.json equals the unsharded one" cmp "full/table1.json" "$w/table1/table1.json"
  check "base $base: every merged file equals the unsharded one" same_files "$w/table1"
done

# A task id outside the array: one line naming the job file, exit 1. A
# merge with a shard missing: one line naming it, exit 1.
set +e
mv array-base-1/shards/shard-0001 shard-0001.aside
bash "$slurm/table1-merge.sbatch" array-base-1/job.sh > /dev/null 2> missing.err
rc_missing=$?
mv shard-0001.aside array-base-1/shards/shard-0001
SLURM_ARRAY_TASK_ID=3 bash "$slurm/table1.sbatch" array-base-0/job.sh > /dev/null 2> outside.err
rc=$?
env -u SLURM_ARRAY_TASK_ID bash "$slurm/table1.sbatch" array-base-0/job.sh > /dev/null 2> unset.err
rc_unset=$?
"$slurm/submit-table1" --shards 0 --out x -- "${args[@]}" 2> zero.err
rc_zero=$?
"$slurm/submit-table1" --shards 2 --out x --actsee "$actsee" -- "${args[@]}" --shard 0/2 2> shard.err
rc_shard=$?
set -e
check "task 3 of a 0-based array of 3 exits 1" test "$rc" -eq 1
check "... with one line naming the job file" \
  bash -c '[[ $(wc -l < outside.err) -eq 1 ]] && grep -q "array-base-0/job.sh: task id 3 is outside the array 0-2" outside.err'
check "a merge with shard 1 missing exits 1 naming it" \
  bash -c "[[ $rc_missing -eq 1 && \$(wc -l < missing.err) -eq 1 ]] && grep -q 'shard-0001/shard.json: cannot be read' missing.err"
check "no SLURM_ARRAY_TASK_ID is a usage error" test "$rc_unset" -eq 2
check "--shards 0 is a usage error" bash -c "[[ $rc_zero -eq 2 ]] && grep -q 'expected a count in 1..1000' zero.err"
check "--shard among the benchmark arguments is refused" bash -c "[[ $rc_shard -eq 2 ]] && grep -q \"'--shard'\" shard.err"

# submit-table1 through a stand-in sbatch: the array 0-2 (%2), then the
# merge after it, and the merged files.
mkdir -p fake
export FAKE_SBATCH_DIR="$work/fake"
mkdir -p bin; ln -sf "$src/tests/scripts/fake-sbatch" bin/sbatch
PATH="$work/bin:$PATH" "$slurm/submit-table1" --shards 3 --max-running 2 --out submitted --actsee "$actsee" \
  --sbatch=--partition=test -- "${args[@]}" > submit.txt
check "the array is submitted as 0-2%2 with the extra option" \
  bash -c "sed -n 1p fake/calls | grep -q -- '--array=0-2%2 .*--partition=test .*table1.sbatch'"
check "the merge depends on the array (afterok)" \
  bash -c "sed -n 2p fake/calls | grep -q -- '--dependency=afterok:101 .*table1-merge.sbatch'"
check "every task and the merge succeeded" bash -c '[[ $(cat fake/status-101) == ok && $(cat fake/status-102) == ok ]]'
check "the submitted run's table1.json equals the unsharded one" cmp full/table1.json submitted/table1/table1.json
check "each task wrote its log" test -s submitted/logs/table1-101_2.out

# A failed task leaves the merge pending, never run on a partial set.
rm -rf fake/* broken
PATH="$work/bin:$PATH" "$slurm/submit-table1" --shards 2 --out broken --actsee "$actsee" -- \
  --table builtin:synthetic --scenarios no-such-dir --runs 1 > /dev/null
check "after a failed task the merge never runs" \
  bash -c '[[ $(cat fake/status-101) == failed && $(cat fake/status-102) == never && ! -e broken/table1 ]]'

echo "$failures failed"
(( failures == 0 ))
