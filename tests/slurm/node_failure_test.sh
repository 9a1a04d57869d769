#!/usr/bin/env bash
# Opt-in test of scripts/slurm-label on a real Slurm cluster: a node fails while array tasks
# run on it (SLURM_TEST_NODE_FAILURE=1 scripts/test --slurm, or run it against a cluster).
#
#   tests/slurm/node_failure_test.sh BINARY     (SLURM_CONF must point at a running cluster,
#                                                 one node, and this must run as root)
#
# The crash is a power cut as far as the jobs can tell: slurmd, the tasks' slurmstepd and every
# process under them get SIGKILL at once (frozen with SIGSTOP first, so nothing forks or writes
# in between), so no trap runs and no checkpoint is taken. Task 0 also loses its node-local
# scratch (as on a node that does not come back: it must resume from the shared checkpoint);
# task 1 keeps it (a node that reboots with its disk: it resumes from its own database). The
# node is then marked down (`scontrol update state=down`, what slurmctld does itself after
# SlurmdTimeout), slurmd is started again and the node resumed. The test checks that Slurm
# requeued the running tasks by itself (--requeue; nobody runs `requeue`), that the pending task
# waited, that the merge job (afterok on the array) ran, and that the merge equals a single
# `label` process: no run missing, none twice. Once the node is back, task 2 is requeued while
# it runs (`scontrol requeue`: SIGTERM, then requeue, what preemption with PreemptMode=REQUEUE
# does): it must checkpoint on SIGTERM and resume from there.
#
# Sizes: SLURM_TEST_PROBLEMS (30), SLURM_TEST_RUNS (40), SLURM_TEST_TIMEOUT (0.5) s; 3 shards,
# 2 at once. Slurm holds a requeued job for about two minutes; the test lets the tasks start at
# once (scontrol update StartTime=now) unless SLURM_TEST_WAIT_HOLD=1.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
binary="$(readlink -f "${1:?usage: $0 BINARY}")"
me="slurm node-failure test"
tmp="$(mktemp -d /tmp/ompl_portfolio-slurm-node-test.XXXXXX)"
# shellcheck source=tests/slurm/lib.sh
source "$root/tests/slurm/lib.sh"

problems_count="${SLURM_TEST_PROBLEMS:-30}"
runs="${SLURM_TEST_RUNS:-40}"
timeout="${SLURM_TEST_TIMEOUT:-0.5}"
planners="RRTConnect,RRT"
shards=3
throttle=2
out="$tmp/job"
scratch="$tmp/scratch"
mkdir -p "$scratch"
((EUID == 0)) || fail "runs as root (it stops and starts slurmd)"
node="$(sinfo -h -N -o %N | head -1)"
[[ "$(sinfo -h -N -o %N | sort -u | wc -l)" == 1 ]] || fail "needs a single-node cluster (scripts/slurm-local)"
slurmd_pid_file="$(scontrol show config | sed -n 's/^SlurmdPidFile *= *//p')"
[[ -s "$slurmd_pid_file" ]] || fail "no slurmd pid file ($slurmd_pid_file)"

# Whatever happens, the cluster is left up: the test's jobs cancelled, slurmd running, the node resumed.
restore_cluster() {
    local pid i
    pid="$(cat "$slurmd_pid_file" 2>/dev/null)"
    for ((i = 0; i < 50; ++i)); do # a SIGKILLed slurmd may take a moment to go
        [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null && [[ "$(ps -o stat= -p "$pid")" != Z* ]] && break
        pid=""
        sleep 0.1
    done
    [[ -n "$pid" ]] || slurmd -f "$SLURM_CONF" || true
    scontrol update nodename="$node" state=resume 2>/dev/null || true
    [[ -n "${array_id:-}" ]] && scancel "$array_id" "$merge_id" 2>/dev/null
    return 0
}
trap restore_cluster EXIT
# The node must be up before anything is submitted (an earlier failed run may have left it down).
deadline=$((SECONDS + 120))
until sinfo -h -N -o %T | grep -qE '^(idle|mixed)$'; do
    ((SECONDS < deadline)) || fail "node $node is $(sinfo -h -N -o %T), not idle, after 120 s"
    scontrol update nodename="$node" state=resume 2>/dev/null || true
    sleep 1
done

"$binary" generate --count "$problems_count" --seed 17 --out "$tmp/problems.jsonl" >/dev/null
label_options=(--planners "$planners" --runs "$runs" --timeout "$timeout")
expected_runs=$((problems_count * 2 * runs))

start="$(now)"
read -r array_id merge_id < <("$root/scripts/slurm-label" submit --problems "$tmp/problems.jsonl" --out "$out" \
    --shards "$shards" --throttle "$throttle" --cpus 1 --scratch "$scratch" --checkpoint-every 2 \
    --binary "$binary" "${label_options[@]}" 2>/dev/null)
note "array job $array_id ($shards tasks, $throttle at once), merge job $merge_id"
live_db() { echo "$scratch/ompl_portfolio-$array_id-$1/shard-$(($1 + 1))-of-$shards.db"; }
checkpoint_db() { echo "$out/shards/shard-$(($1 + 1))-of-$shards.partial.db"; }

# Crash once both running tasks have a checkpoint and task 0 has labelled past its checkpoint
# (so the crash destroys runs that must then be labelled again, not duplicated).
deadline=$((SECONDS + 300))
while :; do
    ((SECONDS < deadline)) || fail "tasks 0 and 1 did not checkpoint within 300 s"
    [[ -f "$out/shards/shard-1-of-$shards.db" ]] && fail "task 0 finished before the crash; make the test larger"
    c0="$(runs_in "$(checkpoint_db 0)")" c1="$(runs_in "$(checkpoint_db 1)")"
    ((c0 > 0 && c1 > 0 && $(runs_in "$(live_db 0)") > c0 + 2)) && break
    sleep 0.1
done
[[ "$(state_of "${array_id}_2")" == PENDING ]] || fail "task 2 is not pending (throttle $throttle)"

# The processes of the node: slurmd, and each running task's slurmstepd with all below it.
descendants() { # PID...: the PIDs and every process below them, from one ps
    ps -e -o pid=,ppid= | awk -v roots="$*" '
        { parent[$1] = $2 }
        END {
            n = split(roots, r, " "); for (i = 1; i <= n; ++i) keep[r[i]] = 1
            do { grew = 0; for (p in parent) if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; grew = 1 } } while (grew)
            for (p in keep) print p
        }'
}
job_id_of() { scontrol show job "$1" -o | sed -n 's/^JobId=\([0-9]*\) .*/\1/p'; }
stepds=()
for t in 0 1; do
    id="$(job_id_of "${array_id}_$t")"
    pid="$(ps -e -o pid=,args= | awk -v step="[$id.batch]" '$2 == "slurmstepd:" && $3 == step { print $1 }')"
    [[ -n "$pid" ]] || fail "no slurmstepd for task $t (job $id)"
    stepds+=("$pid")
done
slurmd_pid="$(<"$slurmd_pid_file")"
mapfile -t victims < <(descendants "$slurmd_pid" "${stepds[@]}")
kill -STOP "${victims[@]}" 2>/dev/null || true
mapfile -t victims < <(descendants "$slurmd_pid" "${stepds[@]}") # whatever forked before the freeze
kill -STOP "${victims[@]}" 2>/dev/null || true
live0="$(runs_in "$(live_db 0)")" live1="$(runs_in "$(live_db 1)")"
c0="$(runs_in "$(checkpoint_db 0)")" c1="$(runs_in "$(checkpoint_db 1)")"
# Still the moment wanted (frozen, nothing changes)? Otherwise thaw everything and give up.
too_late=""
for t in 0 1; do [[ -f "$out/shards/shard-$((t + 1))-of-$shards.db" ]] && too_late="task $t had finished"; done
((live0 > c0 && c0 > 0 && c1 > 0)) || too_late="${too_late:-$live0/$c0 and $live1/$c1 runs (live/checkpoint)}"
if [[ -n "$too_late" ]]; then
    kill -CONT "${victims[@]}" 2>/dev/null || true
    fail "no crash: $too_late at the freeze; make the test larger (SLURM_TEST_RUNS)"
fi
kill -KILL "${victims[@]}" 2>/dev/null || true
crash_at="$(elapsed "$start" "$(now)")"
for p in "${victims[@]}"; do
    while kill -0 "$p" 2>/dev/null; do sleep 0.1; done
done
note "crash at $crash_at s: SIGKILL to slurmd and ${#victims[@]} processes; task 0 had $live0 runs ($c0 checkpointed), task 1 $live1 ($c1 checkpointed)"
rm -rf "$scratch/ompl_portfolio-$array_id-0" # task 0's node-local disk is gone

# What slurmctld does once the node stops answering (here at once instead of after SlurmdTimeout).
scontrol update nodename="$node" state=down reason="node failure test"
deadline=$((SECONDS + 60))
for t in 0 1; do
    while [[ "$(restarts_of "${array_id}_$t")" != 1 || "$(state_of "${array_id}_$t")" != PENDING ]]; do
        ((SECONDS < deadline)) || fail "task $t was not requeued by Slurm: $(scontrol show job "${array_id}_$t" -o)"
        sleep 0.5
    done
done
[[ "$(state_of "${array_id}_2")" == PENDING ]] || fail "task 2 is $(state_of "${array_id}_2") while the node is down"
[[ "$(state_of "$merge_id")" == PENDING ]] || fail "merge job is $(state_of "$merge_id") while tasks are requeued"
reason="$(scontrol show job "${array_id}_0" -o | sed -n 's/.* Reason=\([^ ]*\) .*/\1/p')"
note "Slurm requeued tasks 0 and 1 by itself (Restarts=1, PENDING, Reason=$reason); task 2 and the merge job pending"

# The node comes back: slurmd started again (it inherits this shell's CPU affinity), resumed.
slurmd -f "$SLURM_CONF" || fail "slurmd did not start again"
deadline=$((SECONDS + 60))
until sinfo -h -N -o %T | grep -q .; do
    ((SECONDS < deadline)) || fail "slurmd did not register again"
    sleep 0.5
done
scontrol update nodename="$node" state=resume 2>/dev/null || true
until sinfo -h -N -o %T | grep -qE '^(idle|mixed|allocated)'; do
    ((SECONDS < deadline)) || fail "node is $(sinfo -h -N -o %T) after resume"
    sleep 0.5
done
back_at="$(elapsed "$start" "$(now)")"
if [[ "${SLURM_TEST_WAIT_HOLD:-0}" != 1 ]]; then
    for t in 0 1; do scontrol update jobid="${array_id}_$t" StartTime=now >/dev/null 2>&1 || true; done
fi
note "node back at $back_at s"

# Preemption as PreemptMode=REQUEUE does it: `scontrol requeue` of a running task makes Slurm send
# it SIGTERM (SIGKILL after KillWait) and queue it again. Task 2 runs once task 0 or 1 is done.
deadline=$((SECONDS + 300))
until (($(runs_in "$(live_db 2)") >= 5)); do
    ((SECONDS < deadline)) || fail "task 2 did not start labelling within 300 s"
    [[ -f "$out/shards/shard-3-of-$shards.db" ]] && fail "task 2 finished before it could be preempted; make the test larger"
    sleep 0.1
done
scontrol requeue "${array_id}_2" || fail "scontrol requeue of the running task 2 failed"
preempt_at="$(elapsed "$start" "$(now)")"
deadline=$((SECONDS + 60))
until [[ "$(restarts_of "${array_id}_2")" == 1 && "$(state_of "${array_id}_2")" == PENDING ]]; do
    ((SECONDS < deadline)) || fail "task 2 was not requeued: $(scontrol show job "${array_id}_2" -o)"
    sleep 0.5
done
[[ "${SLURM_TEST_WAIT_HOLD:-0}" == 1 ]] || scontrol update jobid="${array_id}_2" StartTime=now >/dev/null 2>&1 || true
note "task 2 requeued by scontrol requeue at $preempt_at s (as preemption does)"

wait_completed "$merge_id" 900 "merge job"
cluster_wall="$(elapsed "$start" "$(now)")"
log0="$out/logs/task-0.log" log1="$out/logs/task-1.log"
grep -q "attempt 2" "$log0" || fail "task 0 has no second attempt: $(cat "$log0")"
from0="$(sed -n 's/.*resuming from the checkpoint (\([0-9]*\) runs.*/\1/p' "$log0" | tail -1)"
[[ "$from0" == "$c0" ]] || fail "task 0 resumed from '$from0' runs, its checkpoint held $c0: $(cat "$log0")"
from1="$(sed -n 's/.*resuming with \([0-9]*\) runs already labelled.*/\1/p' "$log1" | tail -1)"
if [[ -z "$from1" ]] || ((from1 < live1)); then fail "task 1 resumed with '$from1' runs, its database held $live1: $(cat "$log1")"; fi
grep -q "resuming from the checkpoint" <(grep -A99 "attempt 2" "$log1") &&
    fail "task 1 took the checkpoint over its own larger database: $(cat "$log1")"
log2="$out/logs/task-2.log"
grep -q "stopped by a signal" "$log2" || fail "task 2 did not stop on the preemption's SIGTERM: $(cat "$log2")"
at_term="$(grep -B1 "stopped by a signal" "$log2" | sed -n 's/.*checkpoint: \([0-9]*\) runs.*/\1/p' | head -1)"
[[ -n "$at_term" ]] || fail "task 2 took no checkpoint when it was stopped: $(cat "$log2")"
from2="$(sed -n 's/.*resuming with \([0-9]*\) runs already labelled.*/\1/p' "$log2" | tail -1)"
if [[ -z "$from2" ]] || ((from2 < at_term)); then fail "task 2 resumed with '$from2' runs, it had $at_term at SIGTERM: $(cat "$log2")"; fi
for t in 0 1 2; do [[ -f "$out/shards/shard-$((t + 1))-of-$shards.db" ]] || fail "shard $((t + 1)) not published"; done

"$binary" label --problems "$out/problems.jsonl" --db "$tmp/single.db" "${label_options[@]}" --jobs 2 --progress none >/dev/null
"$binary" check --problems "$out/problems.jsonl" --db "$out/labels.db" "${label_options[@]}" >/dev/null ||
    fail "merged database is not complete"
count="$(expect_same_as_single "$out/labels.db" "$tmp/single.db" "$expected_runs")"

echo "$me: PASS: $problems_count problems x 2 planners x $runs runs, timeout $timeout s = $expected_runs runs, $shards shards, $throttle at once"
echo "$me:   node crash at ${crash_at} s (SIGKILL to slurmd and the ${#victims[@]} processes of tasks 0 and 1; node marked down): Slurm requeued both running tasks by itself (Restarts=1), task 2 and the merge waited"
echo "$me:   task 0 lost its scratch with $live0 runs and resumed from its checkpoint of $c0 ($((live0 - c0)) runs labelled again); task 1 kept its scratch with $live1 runs and resumed with $from1"
echo "$me:   preemption: task 2 requeued while running (scontrol requeue, at ${preempt_at} s): SIGTERM, it checkpointed $at_term runs, stopped, and resumed with $from2"
echo "$me:   node back at ${back_at} s; merge job ran at ${cluster_wall} s; merged == single process: $count runs, the same (problem, planner, run index, seed) and problem lines, none missing, none twice"
rm -rf "$tmp"
