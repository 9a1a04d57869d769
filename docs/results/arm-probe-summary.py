# Summarise a label database of arm problems (probe for issue 13).
import sqlite3, statistics, json, sys, collections
db = sys.argv[1]
c = sqlite3.connect('file:%s?mode=ro' % db, uri=True)
rows = c.execute('select problem_id, planner, solved, wall_s, cpu_s, status, timeout_s from runs').fetchall()
lines = {p: json.loads(l) for p, l in c.execute('select problem_id, line from problems')}
T = rows[0][6]
by = collections.defaultdict(list)
for p, pl, s, w, cpu, st, t in rows:
    by[(p, pl)].append((s, w, cpu, st))
planners = sorted({r[1] for r in rows})
problems = sorted({r[0] for r in rows})
# mean time per (problem, planner), timeouts / censored at the limit (as the labels count them)
def mean_time(runs, key=1):
    return statistics.mean([r[key] if r[0] else T for r in runs])
print('%-11s %8s %8s %8s %8s %7s %5s' % ('planner', 'med_s', 'mean_s', 'cpu_mean', 'solved%', 'censor', 'wins'))
wins = collections.Counter()
winfam = collections.defaultdict(collections.Counter)
oracle = 0.0
for p in problems:
    best = min(planners, key=lambda pl: mean_time(by[(p, pl)]))
    wins[best] += 1
    winfam[lines[p]['generator']['scene']][best] += 1
    oracle += mean_time(by[(p, best)])
totals = {}
for pl in planners:
    runs = [r for p in problems for r in by[(p, pl)]]
    times = [r[1] if r[0] else T for r in runs]
    cpus = [r[2] for r in runs]
    totals[pl] = sum(mean_time(by[(p, pl)]) for p in problems)
    print('%-11s %8.3f %8.3f %8.3f %7.1f%% %7d %5d' % (pl, statistics.median(times), statistics.mean(times),
          statistics.mean(cpus), 100.0 * sum(r[0] for r in runs) / len(runs),
          sum(r[3] == 'censored' for r in runs), wins[pl]))
sbs = min(totals, key=totals.get)
print('SBS %s total %.2f s, oracle %.2f s, SBS/oracle %.2f' % (sbs, totals[sbs], oracle, totals[sbs] / oracle))
wall = sum(r[3] for r in rows if r[5] != 'censored')
cpu = sum(r[4] for r in rows)
print('executed runs %d (censored %d); sum wall %.0f s, sum cpu %.0f s; per problem wall %.1f s, cpu %.1f s' % (
    sum(r[5] != 'censored' for r in rows), sum(r[5] == 'censored' for r in rows), wall, cpu, wall / len(problems), cpu / len(problems)))
print('status counts', collections.Counter(r[5] for r in rows))
for fam, cnt in sorted(winfam.items()):
    print('  winners in %-16s %s' % (fam, dict(cnt)))
per = collections.defaultdict(float)
for p, pl, s, w, cpu, st, t in rows:
    if st != 'censored':
        per[lines[p]['generator']['robot'] + '/' + lines[p]['generator']['scene']] += w
print('wall s per problem group:', {k: round(v, 1) for k, v in sorted(per.items())})
