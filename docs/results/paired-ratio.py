#!/usr/bin/env python3
# Usage: docs/results/paired-ratio.py BENCHMARK.db geometric_Portfolio geometric_RRTConnect
# (a database of `ompl_portfolio benchmark ... --paired-seeds`: run j of both planners shares a seed)
# Paired ratio of total times (portfolio / planner it runs) with a bootstrap over problems.
import sqlite3, sys, random, statistics
db, a, b = sys.argv[1], sys.argv[2], sys.argv[3]
con = sqlite3.connect(db)
rows = con.execute("""select r.experimentid, r.seed, pc.name, r.time from runs r join plannerConfigs pc on r.plannerid = pc.id
                      where pc.name in (?, ?)""", (a, b)).fetchall()
pairs = {}
for e, s, n, t in rows:
    pairs.setdefault((e, s), {})[n] = t
by_problem = {}
for (e, s), v in pairs.items():
    by_problem.setdefault(e, []).append((v[a], v[b]))
problems = list(by_problem)
def ratio(ps):
    return sum(x for p in ps for x, _ in by_problem[p]) / sum(y for p in ps for _, y in by_problem[p])
rng = random.Random(1)
if len(problems) > 1:
    boots = sorted(ratio([rng.choice(problems) for _ in problems]) for _ in range(2000))
    lo, hi = boots[49], boots[1949]
else:  # one problem: resample its runs
    runs = by_problem[problems[0]]
    def r2(rs): return sum(x for x, _ in rs) / sum(y for _, y in rs)
    boots = sorted(r2([rng.choice(runs) for _ in runs]) for _ in range(2000))
    lo, hi = boots[49], boots[1949]
diffs = [x - y for p in problems for x, y in by_problem[p]]
print(f"{db}: {a} / {b} = {ratio(problems):.3f} [{lo:.3f}, {hi:.3f}], {len(diffs)} paired runs, "
      f"per-run difference median {statistics.median(diffs)*1e6:.1f} us, mean {statistics.mean(diffs)*1e6:.1f} us")
