#!/usr/bin/env bash
# Opt-in test of scripts/slurm-label on a real Slurm cluster (scripts/test --slurm starts one
# with scripts/slurm-local): a small problem set labelled as an array of 4 shards, one task
# killed mid-run with `scancel --signal=KILL` and requeued, the merge checked against a
# single-process run of the same command: same problems, planners, run indices and seeds, no
# run missing, none twice.
#
#   tests/slurm/label_array_test.sh BINARY      (SLURM_CONF must point at a running cluster)
#
# Sizes: SLURM_TEST_PROBLEMS (32), SLURM_TEST_RUNS (10), SLURM_TEST_TIMEOUT (0.5) s.
# SLURM_TEST_TIME_LIMIT=1 adds a job whose time limit is too short (about 4 minutes more).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
binary="$(readlink -f "${1:?usage: $0 BINARY}")"
me="slurm test"

problems_count="${SLURM_TEST_PROBLEMS:-32}"
runs="${SLURM_TEST_RUNS:-10}"
timeout="${SLURM_TEST_TIMEOUT:-0.5}"
planners="RRTConnect,RRT"
shards=4
throttle=2
killed_task=1

tmp="$(mktemp -d /tmp/ompl_portfolio-slurm-test.XXXXXX)"
# shellcheck source=tests/slurm/lib.sh
source "$root/tests/slurm/lib.sh"
out="$tmp/job"
scratch="$tmp/scratch"
mkdir -p "$scratch"

"$binary" generate --count "$problems_count" --seed 16 --out "$tmp/problems.jsonl" >/dev/null
label_options=(--planners "$planners" --runs "$runs" --timeout "$timeout")
expected_runs=$((problems_count * 2 * runs))

# --- the cluster run ----------------------------------------------------------------------
start="$(now)"
read -r array_id merge_id < <("$root/scripts/slurm-label" submit --problems "$tmp/problems.jsonl" --out "$out" \
    --shards "$shards" --throttle "$throttle" --cpus 1 --scratch "$scratch" --checkpoint-every 2 \
    --binary "$binary" "${label_options[@]}")
note "array job $array_id, merge job $merge_id"

# Kill task 1 once its live database holds some runs but not all of its shard.
shard_db="$scratch/ompl_portfolio-$array_id-$killed_task/shard-$((killed_task + 1))-of-$shards.db"
deadline=$((SECONDS + 300))
at_kill=0
while :; do
    ((SECONDS < deadline)) || fail "task $killed_task did not start labelling within 300 s"
    at_kill="$(runs_in "$shard_db")"
    ((at_kill >= 2)) && break
    [[ "$(state_of "${array_id}_$killed_task")" == COMPLETED ]] && fail "task $killed_task finished before it could be killed; make the test larger"
    sleep 0.1
done
scancel --signal=KILL "${array_id}_$killed_task"
kill_at="$(elapsed "$start" "$(now)")"
for _ in $(seq 50); do
    state="$(state_of "${array_id}_$killed_task")"
    [[ "$state" != RUNNING && "$state" != COMPLETING ]] && break
    sleep 0.2
done
at_kill="$(runs_in "$shard_db")"
note "killed task $killed_task with scancel --signal=KILL: state $state, $at_kill runs in its database"
[[ "$state" == CANCELLED || "$state" == FAILED ]] || fail "killed task is $state, not CANCELLED/FAILED"

# Let the other tasks finish; the merge job must not run, and a merge now must refuse.
deadline=$((SECONDS + 600))
for t in $(seq 0 $((shards - 1))); do
    ((t == killed_task)) && continue
    while [[ "$(state_of "${array_id}_$t")" != COMPLETED ]]; do
        ((SECONDS < deadline)) || fail "task $t did not complete"
        s="$(state_of "${array_id}_$t")"
        [[ "$s" == FAILED || "$s" == CANCELLED || "$s" == TIMEOUT ]] && fail "task $t ended $s (log: $out/logs/task-$t.log)"
        sleep 0.5
    done
done
merge_state="$(state_of "$merge_id")"
[[ "$merge_state" == PENDING ]] || fail "merge job is $merge_state while a task is missing"
if "$root/scripts/slurm-label" --out "$out" merge >"$tmp/refused.txt" 2>&1; then
    fail "merge accepted a missing shard: $(cat "$tmp/refused.txt")"
fi
grep -q "refusing to merge: 1 of $shards shards are not complete" "$tmp/refused.txt" ||
    fail "merge refusal does not count the missing shard: $(cat "$tmp/refused.txt")"
grep -q "missing shard $((killed_task + 1))/$shards (task $killed_task" "$tmp/refused.txt" ||
    fail "merge refusal does not name shard $((killed_task + 1))/$shards: $(cat "$tmp/refused.txt")"
refusal="$(grep 'missing shard' "$tmp/refused.txt" | sed 's/^ *//')"
note "merge refused: $refusal"
# The merge job itself, run now by Slurm (no dependency): it must fail and name the shard.
refused_job="$(sbatch --parsable "$out/job/merge.sbatch")"
refused_job="${refused_job%%;*}"
deadline=$((SECONDS + 120))
while :; do
    s="$(state_of "$refused_job")"
    [[ "$s" == FAILED ]] && break
    [[ "$s" == COMPLETED ]] && fail "the merge job accepted a missing shard: $(cat "$out/logs/merge-$refused_job.log")"
    ((SECONDS < deadline)) || fail "the early merge job did not end within 120 s (state $s)"
    sleep 0.5
done
grep -q "missing shard $((killed_task + 1))/$shards (task $killed_task" "$out/logs/merge-$refused_job.log" ||
    fail "the failed merge job does not name shard $((killed_task + 1))/$shards: $(cat "$out/logs/merge-$refused_job.log")"
[[ ! -f "$out/labels.db" ]] || fail "the refused merge job wrote labels.db"
refused_exit="$(scontrol show job "$refused_job" -o | sed -n 's/.* ExitCode=\([0-9:]*\) .*/\1/p')"
note "merge job $refused_job submitted without its dependency: FAILED (exit $refused_exit), its log names the missing shard"
"$root/scripts/slurm-label" --out "$out" merge --partial >"$tmp/partial.txt" 2>&1 || fail "partial merge failed: $(cat "$tmp/partial.txt")"
[[ -f "$out/labels.partial.db" ]] || fail "partial merge wrote no labels.partial.db"
note "partial merge while the shard is missing: $(runs_in "$out/labels.partial.db") runs of $expected_runs"

# Requeue what failed (found by the script: the killed task); it continues its shard and the
# merge job follows.
requeue_at="$(elapsed "$start" "$(now)")"
"$root/scripts/slurm-label" --out "$out" requeue >"$tmp/requeue.txt" 2>&1 || fail "requeue failed: $(cat "$tmp/requeue.txt")"
sed "s/^/$me: /" "$tmp/requeue.txt" >&2
grep -q "requeued task ${array_id}_$killed_task " "$tmp/requeue.txt" || fail "requeue did not find task $killed_task"
[[ "$(grep -c "requeued task" "$tmp/requeue.txt")" == 1 ]] || fail "requeue requeued more than the killed task"
# shellcheck source=/dev/null
source "$out/job/ids" # the merge job id, if requeue had to submit a new one
wait_completed "$merge_id" 600 "the merge job after the requeue"
cluster_wall="$(elapsed "$start" "$(now)")"
grep -q "resuming with" "$out/logs/task-$killed_task.log" ||
    fail "the requeued task did not resume: $(cat "$out/logs/task-$killed_task.log")"
resumed="$(sed -n 's/.*resuming with \([0-9]*\) runs already labelled.*/\1/p' "$out/logs/task-$killed_task.log" | tail -1)"
((resumed >= at_kill && resumed > 0)) || fail "requeued task resumed with $resumed runs, the kill left $at_kill"
note "requeued task resumed with $resumed runs already labelled"
[[ -f "$out/labels.db" ]] || fail "no merged $out/labels.db"

# --- the same array without a kill, for the figures -----------------------------------------
start="$(now)"
read -r clean_array clean_merge < <("$root/scripts/slurm-label" submit --problems "$tmp/problems.jsonl" \
    --out "$tmp/clean" --shards "$shards" --throttle "$throttle" --cpus 1 --scratch "$scratch" \
    --binary "$binary" "${label_options[@]}" 2>/dev/null)
wait_completed "$clean_merge" 600 "the merge job of the array without a kill"
clean_wall="$(elapsed "$start" "$(now)")"
task_seconds="$(for t in $(seq 0 $((shards - 1))); do scontrol show job "${clean_array}_$t" -o |
    sed -n 's/.* RunTime=\([0-9:]*\) .*/\1/p'; done | awk -F: '{ s += $1 * 3600 + $2 * 60 + $3 } END { print s }')"

# --- the single-process run of the same command --------------------------------------------
start="$(now)"
"$binary" label --problems "$out/problems.jsonl" --db "$tmp/single.db" "${label_options[@]}" --jobs 2 --progress none >/dev/null
single_wall="$(elapsed "$start" "$(now)")"

# --- the comparison -----------------------------------------------------------------------
"$binary" check --problems "$out/problems.jsonl" --db "$out/labels.db" "${label_options[@]}" >/dev/null ||
    fail "merged database is not complete"
cmp -s <(keys "$tmp/clean/labels.db") <(keys "$tmp/single.db") || fail "the array without a kill and the single process differ"
merged_count="$(expect_same_as_single "$out/labels.db" "$tmp/single.db" "$expected_runs")"
same_outcome="$(sqlite3 -readonly "$out/labels.db" "ATTACH '$tmp/single.db' AS s; SELECT count(*) FROM runs r JOIN s.runs t USING (problem_id, planner, run_index) WHERE r.status = t.status")"

cluster_rate="$(rate "$expected_runs" "$cluster_wall")"
single_rate="$(rate "$expected_runs" "$single_wall")"
echo "$me: PASS: $problems_count problems x 2 planners ($planners) x $runs runs, timeout $timeout s = $expected_runs runs"
echo "$me:   cluster: $shards array tasks (1 CPU each, at most $throttle at once) + merge job: ${cluster_wall} s wall from submit to merged, $cluster_rate runs/s (including the kill, the refused merge and the requeue)"
echo "$me:   kill + requeue: task $killed_task killed by scancel --signal=KILL at ${kill_at} s with $at_kill runs stored; merge refused ($refusal), and so did a merge job run by Slurm without its dependency (FAILED, exit $refused_exit); requeued at ${requeue_at} s once the other tasks were done, resumed with $resumed runs, completed; merge job ran"
clean_rate="$(rate "$expected_runs" "$clean_wall")"
echo "$me:   the same array without a kill: ${clean_wall} s wall from submit to merged, $clean_rate runs/s (tasks ran ${task_seconds} s in all)"
echo "$me:   single process (--jobs 2): ${single_wall} s, $single_rate runs/s"
echo "$me:   merged == single process: $merged_count runs, the same (problem, planner, run index, seed) and problem lines, none missing, none twice; the same status in $same_outcome of $expected_runs runs"

# --- optional: a time limit that is too short (SLURM_TEST_TIME_LIMIT=1, ~2 more minutes) ------
if [[ "${SLURM_TEST_TIME_LIMIT:-0}" == 1 ]]; then
    # One shard of about 40 s of work, a 2-minute limit and --requeue-before 105: USR1 is due
    # 15 s into each attempt (Slurm may send it up to a minute early, even while the task starts),
    # the task checkpoints and requeues itself, the next attempt resumes, until the shard is done;
    # the merge job (afterok on the array) still runs. Slurm holds each requeued attempt about
    # two minutes; the test lets it start at once (StartTime=now) unless SLURM_TEST_WAIT_HOLD=1.
    "$binary" generate --count 16 --seed 16 --out "$tmp/limit.jsonl" >/dev/null
    limit_options=(--planners "$planners" --runs 40 --timeout "$timeout")
    start="$(now)"
    read -r limit_array limit_merge < <("$root/scripts/slurm-label" submit --problems "$tmp/limit.jsonl" \
        --out "$tmp/limit" --shards 1 --cpus 1 --time 2 --requeue-before 105 --checkpoint-every 5 \
        --scratch "$scratch" --binary "$binary" "${limit_options[@]}" 2>/dev/null)
    deadline=$((SECONDS + 900))
    while [[ "$(state_of "$limit_merge")" != COMPLETED ]]; do
        ((SECONDS < deadline)) || fail "the time-limited job did not finish within 900 s"
        s="$(state_of "${limit_array}_0")"
        [[ "$s" == TIMEOUT || "$s" == FAILED || "$s" == CANCELLED ]] &&
            fail "the time-limited task ended $s: $(cat "$tmp/limit/logs/task-0.log")"
        if [[ "$s" == PENDING && "${SLURM_TEST_WAIT_HOLD:-0}" != 1 ]]; then
            scontrol update jobid="${limit_array}_0" StartTime=now >/dev/null 2>&1 || true
        fi
        sleep 0.5
    done
    limit_wall="$(elapsed "$start" "$(now)")"
    log="$tmp/limit/logs/task-0.log"
    requeues="$(grep -c "time limit near: requeueing this task" "$log" || true)"
    early="$(grep -c "signalled while starting" "$log" || true)"
    ((requeues >= 1)) || fail "the time-limited task never requeued itself: $(cat "$log")"
    grep -q "resuming with" "$log" || fail "the requeued task did not resume: $(cat "$log")"
    limit_runs=$((16 * 2 * 40))
    "$binary" label --problems "$tmp/limit/problems.jsonl" --db "$tmp/limit-single.db" "${limit_options[@]}" --jobs 2 \
        --progress none >/dev/null
    count="$(expect_same_as_single "$tmp/limit/labels.db" "$tmp/limit-single.db" "$limit_runs")"
    echo "$me:   time limit: 1 task of $limit_runs runs with --time 2 --requeue-before 105 requeued itself $requeues times ($early of them signalled while still starting), resumed each time, merged in ${limit_wall} s; the same $count runs and seeds as a single process, none twice"
fi
rm -rf "$tmp"
