#!/usr/bin/env bash
# scripts/slurm-label without a cluster (ctest SlurmLabelScript, in the default suite): option
# and config errors, the sbatch scripts of --dry-run, and the array tasks and the merge run by
# hand with the variables Slurm sets: a task resumes from a checkpoint, publishes only a
# complete shard, the merge refuses missing shards and the result equals one label process.
#
#   tests/slurm/slurm_label_script_test.sh BINARY
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
binary="$(readlink -f "${1:?usage: $0 BINARY}")"
script="$root/scripts/slurm-label"
tmp="$(mktemp -d /tmp/ompl_portfolio-slurm-label-test.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# A command that must fail with one line on stderr containing TEXT.
expect_error() { # TEXT COMMAND...
    local text="$1" err
    shift
    if "$@" >/dev/null 2>"$tmp/err"; then fail "succeeded: $*"; fi
    err="$(cat "$tmp/err")"
    [[ "$(wc -l <"$tmp/err")" == 1 ]] || fail "not one line of stderr for '$*': $err"
    [[ "$err" == *"$text"* ]] || fail "stderr of '$*' does not say '$text': $err"
}

"$binary" generate --count 10 --seed 7 --out "$tmp/problems.jsonl" >/dev/null
options=(--planners RRTConnect,RRT --runs 2 --timeout 0.2)
submit=("$script" submit --problems "$tmp/problems.jsonl" --binary "$binary" --dry-run "${options[@]}")

# --- bad input ------------------------------------------------------------------------------
expect_error "--out DIR is required" "${submit[@]}" --shards 4
expect_error "--shards must be a positive number, got '0'" "${submit[@]}" --out "$tmp/a" --shards 0
expect_error "--throttle must be a positive number" "${submit[@]}" --out "$tmp/a" --shards 4 --throttle x
expect_error "unknown option '--shard'" "${submit[@]}" --out "$tmp/a" --shard 4
expect_error "bad label options: unknown planner 'Nope'" "${submit[@]}" --out "$tmp/a" --shards 4 --planners Nope
expect_error "bad label options: --runs must be at least 1" "${submit[@]}" --out "$tmp/a" --shards 4 --runs 0
expect_error "problem file '$tmp/none.jsonl' does not exist" "$script" submit --problems "$tmp/none.jsonl" \
    --out "$tmp/a" --shards 4 --dry-run
expect_error "no action given" "$script" --out "$tmp/a"
printf 'shards = 4\nbogus line\n' >"$tmp/bad.conf"
expect_error "bad.conf:2: expected 'name = value'" "${submit[@]}" --config "$tmp/bad.conf" --out "$tmp/a"
printf 'shard = 4\n' >"$tmp/bad.conf"
expect_error "bad.conf:1: unknown option 'shard'" "${submit[@]}" --config "$tmp/bad.conf" --out "$tmp/a"
printf 'out = $OMPL_PORTFOLIO_UNSET_VARIABLE/x\n' >"$tmp/bad.conf"
expect_error "bad.conf:1: \$OMPL_PORTFOLIO_UNSET_VARIABLE is not set" "${submit[@]}" --config "$tmp/bad.conf"
expect_error "not a slurm-label job directory" "$script" --out "$tmp/a" merge
[[ ! -e "$tmp/a" ]] || fail "a failed submit left $tmp/a"

# --- dry run: the sbatch scripts, from a config with the command line overriding it ---------
out="$tmp/job"
printf '# comment\nshards = 4\nthrottle = 2\ncpus = 3\ntime = 0:30:00\npartition = $PARTITION_FOR_TEST  # env\n' \
    >"$tmp/good.conf"
PARTITION_FOR_TEST=short "${submit[@]}" --config "$tmp/good.conf" --out "$out" --cpus 1 --scratch "$tmp/scratch" \
    >"$tmp/dry.txt"
grep -q "^sbatch --parsable $out/job/label.sbatch$" "$tmp/dry.txt" || fail "dry run: $(cat "$tmp/dry.txt")"
grep -q -- "--dependency=afterok:<array job id> $out/job/merge.sbatch" "$tmp/dry.txt" || fail "dry run: no merge"
for line in "#SBATCH --array=0-3%2" "#SBATCH --cpus-per-task=1" "#SBATCH --time=0:30:00" \
    "#SBATCH --signal=B:USR1@120" "#SBATCH --requeue" "#SBATCH --partition=short" \
    "#SBATCH --output=$out/logs/task-%a.log"; do
    grep -qxF -- "$line" "$out/job/label.sbatch" || fail "label.sbatch lacks '$line': $(cat "$out/job/label.sbatch")"
done
grep -qxF -- "#SBATCH --partition=short" "$out/job/merge.sbatch" || fail "merge.sbatch lacks the partition"
cmp -s "$tmp/problems.jsonl" "$out/problems.jsonl" || fail "problem file not copied"
PARTITION_FOR_TEST=short expect_error "holds a job with other settings" "${submit[@]}" --config "$tmp/good.conf" --out "$out" --cpus 2 \
    --scratch "$tmp/scratch"
PARTITION_FOR_TEST=short "${submit[@]}" --config "$tmp/good.conf" --out "$out" --cpus 1 --scratch "$tmp/scratch" \
    >/dev/null 2>"$tmp/err" || fail "the same submit again was refused: $(cat "$tmp/err")"

# --- label-arm --slurm: a subset of the arm set, with the arm budget overridden ---------------
"$root/scripts/label-arm" --slurm --out "$tmp/arm" --shards 2 --limit 3 --runs 2 --timeout 3 \
    --binary "$binary" --dry-run >"$tmp/arm.txt" 2>&1 || fail "label-arm --slurm --dry-run: $(cat "$tmp/arm.txt")"
cmp -s <(grep . "$root/data/arm/problems.jsonl" | head -3) "$tmp/arm/problems.jsonl" ||
    fail "label-arm --limit 3 did not submit the first 3 arm problems"
for line in "planners=arm" "runs=2" "timeout=3" "shards=2"; do
    grep -qx "$line" "$tmp/arm/job/settings" || fail "label-arm settings lack '$line': $(cat "$tmp/arm/job/settings")"
done
expect_error "--limit 2000: '$root/data/arm/problems.jsonl' holds only" "$root/scripts/label-arm" --slurm \
    --out "$tmp/arm2" --shards 2 --limit 2000 --binary "$binary" --dry-run

# --- tasks and merge by hand, as Slurm runs them ----------------------------------------------
task() { # T: run array task T of job 90
    SLURM_ARRAY_JOB_ID=90 SLURM_JOB_ID=$((100 + $1)) SLURM_ARRAY_TASK_ID="$1" \
        bash "$out/job/slurm-label" --out "$out" task >"$tmp/task-$1.txt" 2>&1 ||
        fail "task $1 failed: $(cat "$tmp/task-$1.txt")"
}
expect_merge_refusal() { # TEXT...
    if bash "$out/job/slurm-label" --out "$out" merge >"$tmp/merge.txt" 2>&1; then
        fail "merge accepted missing shards: $(cat "$tmp/merge.txt")"
    fi
    local text
    for text in "$@"; do
        grep -qF -- "$text" "$tmp/merge.txt" || fail "merge refusal does not say '$text': $(cat "$tmp/merge.txt")"
    done
}
expect_merge_refusal "refusing to merge: 4 of 4 shards are not complete" "missing shard 1/4 (task 0: no database)"
for t in 0 2 3; do task "$t"; done
expect_merge_refusal "refusing to merge: 1 of 4 shards are not complete" "missing shard 2/4 (task 1: no database)"
grep -q "missing shard 1/4" "$tmp/merge.txt" && fail "merge names a published shard: $(cat "$tmp/merge.txt")"
bash "$out/job/slurm-label" --out "$out" merge --partial >"$tmp/partial.txt" 2>&1 ||
    fail "partial merge failed: $(cat "$tmp/partial.txt")"
grep -q "missing shard 2/4" "$tmp/partial.txt" || fail "partial merge does not name the missing shard"
[[ -f "$out/labels.partial.db" && ! -f "$out/labels.db" ]] || fail "partial merge wrote the wrong file"
[[ ! -d "$tmp/scratch/ompl_portfolio-90-0" ]] || fail "a published task left its scratch directory"

# Task 1 as after a kill on another node: its checkpoint holds run 0 of every pair.
"$binary" label --problems "$out/problems.jsonl" "${options[@]}" --shard 2/4 --jobs 2 --progress none \
    --db "$tmp/full.db" >/dev/null
sqlite3 "$tmp/full.db" "DELETE FROM runs WHERE run_index = 1"
checkpoint_runs="$(sqlite3 "$tmp/full.db" "SELECT count(*) FROM runs")"
sqlite3 -readonly "$tmp/full.db" "VACUUM INTO '$out/shards/shard-2-of-4.partial.db'"
expect_merge_refusal "missing shard 2/4 (task 1: not finished, checkpoint only)"
task 1
grep -qF "resuming from the checkpoint ($checkpoint_runs runs)" "$tmp/task-1.txt" ||
    fail "task 1 did not resume from the checkpoint: $(cat "$tmp/task-1.txt")"
grep -q "$checkpoint_runs already present" "$tmp/task-1.txt" || fail "task 1 ran checkpointed runs again"
[[ ! -f "$out/shards/shard-2-of-4.partial.db" ]] || fail "the checkpoint of a published shard was kept"
task 0
grep -q "already published: shard 1/4 complete" "$tmp/task-0.txt" || fail "a finished task ran again"

# A published shard that lost a run (damaged on the shared filesystem, or replaced by hand): the
# merge names it as incomplete, with what check found missing.
cp "$out/shards/shard-3-of-4.db" "$tmp/shard-3.db"
sqlite3 "$out/shards/shard-3-of-4.db" "DELETE FROM runs WHERE run_index = 1 AND planner = 'RRT' AND problem_id = (SELECT min(problem_id) FROM runs)"
expect_merge_refusal "refusing to merge: 1 of 4 shards are not complete" "incomplete shard 3/4 (task 2: shard 3/4 incomplete: 1 of 20 runs missing"
grep -q "shard [124]/4" "$tmp/merge.txt" && fail "merge names a complete shard: $(cat "$tmp/merge.txt")"
cp "$tmp/shard-3.db" "$out/shards/shard-3-of-4.db"

bash "$out/job/slurm-label" --out "$out" merge >"$tmp/merge.txt" 2>&1 || fail "merge failed: $(cat "$tmp/merge.txt")"
grep -q "merged: shard 1/1 complete: 10 problems, 40 runs" "$tmp/merge.txt" || fail "merge: $(cat "$tmp/merge.txt")"
"$binary" check --problems "$out/problems.jsonl" "${options[@]}" --db "$out/labels.db" >/dev/null ||
    fail "labels.db is not complete"
"$binary" label --problems "$out/problems.jsonl" "${options[@]}" --jobs 2 --progress none --db "$tmp/single.db" >/dev/null
keys() { sqlite3 -readonly "$1" "SELECT problem_id, planner, run_index, seed FROM runs ORDER BY 1, 2, 3"; }
[[ "$(keys "$out/labels.db")" == "$(keys "$tmp/single.db")" ]] || fail "merged runs differ from one label process"
echo "slurm-label script test: passed"
