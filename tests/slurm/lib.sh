# shellcheck shell=bash
# Helpers of the opt-in Slurm tests (sourced; SLURM_CONF points at a running cluster).
# The sourcing script sets `me` (its name in messages) and `tmp` (its scratch directory).
# shellcheck disable=SC2154

fail() {
    echo "$me: FAIL: $*" >&2
    echo "$me: files kept in $tmp" >&2
    exit 1
}
note() { echo "$me: $*" >&2; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
rate() { awk -v n="$1" -v t="$2" 'BEGIN { printf "%.1f", n / t }'; }

# A job's (or array task's, A_T) state and restart count as scontrol shows them.
state_of() { scontrol show job "$1" -o 2>/dev/null | sed -n 's/.* JobState=\([A-Z_]*\) .*/\1/p' | head -1; }
restarts_of() { scontrol show job "$1" -o 2>/dev/null | sed -n 's/.* Restarts=\([0-9]*\) .*/\1/p' | head -1; }

# Runs stored in a label database (0 if it does not exist yet or cannot be read).
runs_in() { [[ -f "$1" ]] && sqlite3 -readonly "$1" "SELECT count(*) FROM runs" 2>/dev/null || echo 0; }

# What must be equal to a single-process run: one line per run, sorted.
keys() { sqlite3 -readonly "$1" "SELECT problem_id, planner, run_index, seed FROM runs ORDER BY 1, 2, 3"; }

# The problem lines of a label database, in id order.
problem_lines() { sqlite3 -readonly "$1" "SELECT problem_id || line FROM problems ORDER BY problem_id"; }

# Wait until job J is COMPLETED; fail if it ends otherwise or after SECONDS. Prints nothing.
wait_completed() { # J SECONDS WHAT
    local deadline=$((SECONDS + $2)) s
    while :; do
        s="$(state_of "$1")"
        [[ "$s" == COMPLETED ]] && return 0
        [[ -z "$s" || "$s" == PENDING || "$s" == RUNNING || "$s" == COMPLETING || "$s" == CONFIGURING ||
            "$s" == REQUEUED ]] || fail "$3 (job $1) ended $s"
        ((SECONDS < deadline)) || fail "$3 (job $1) did not complete within $2 s (state $s)"
        sleep 0.5
    done
}

# The merged database of a job directory equals a single `label` process of the same command:
# the same problem lines and (problem, planner, run index, seed) rows, EXPECTED of them, none
# twice. Prints the number of runs.
expect_same_as_single() { # MERGED SINGLE EXPECTED
    local merged="$tmp/merged.$$.keys" single="$tmp/single.$$.keys" count distinct
    keys "$1" >"$merged"
    keys "$2" >"$single"
    count="$(wc -l <"$merged")"
    distinct="$(cut -d'|' -f1-3 "$merged" | sort -u | wc -l)"
    ((count == $3)) || fail "$1 has $count runs, expected $3"
    ((distinct == count)) || fail "$1 holds a run twice"
    cmp -s "$merged" "$single" || fail "$1 and the single process differ: $(diff "$merged" "$single" | head -5)"
    [[ "$(problem_lines "$1")" == "$(problem_lines "$2")" ]] || fail "$1 and the single process have other problems"
    rm -f "$merged" "$single"
    echo "$count"
}
