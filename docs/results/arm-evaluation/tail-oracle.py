#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# How much of the arm gap a model's predictions could close if the heavy tail were known: each
# planner's predicted time plus (its share of the problem's own runs slower than 1 s) x 10 s,
# picked as is and with a switch margin of 2 against SBL. The share comes from the labels being
# scored, so this is a bound, not a selector. Usage (docs/results/arm-evaluation/README.md):
#   tail-oracle.py LABELS.db PREDICTIONS.jsonl      # lines of `ompl_portfolio predict --json`
import collections, json, sqlite3, sys

db = sqlite3.connect('file:%s?mode=ro' % sys.argv[1], uri=True)
runs = collections.defaultdict(list)
for pid, planner, solved, wall, limit in db.execute(
        'select problem_id, planner, solved, wall_s, timeout_s from runs'):
    runs[(pid, planner)].append(wall if solved else limit)
mean = lambda pid, pl: sum(runs[(pid, pl)]) / len(runs[(pid, pl)])
slow = lambda pid, pl: sum(1 for t in runs[(pid, pl)] if t > 1.0) / len(runs[(pid, pl)])
problems = [json.loads(line) for line in open(sys.argv[2]) if line.strip()]
sbs = sum(mean(p['id'], 'SBL') for p in problems)
oracle = sum(min(mean(p['id'], pl) for pl in p['predicted_s']) for p in problems)
raw = tail = margin = 0.0
for p in problems:
    raw += mean(p['id'], p['ranking'][0])
    score = {pl: t + 10.0 * slow(p['id'], pl) for pl, t in p['predicted_s'].items()}
    best = min(score, key=score.get)
    tail += mean(p['id'], best)
    margin += mean(p['id'], best if score['SBL'] > 2.0 * score[best] else 'SBL')
gap = lambda total: (sbs - total) / (sbs - oracle)
print('%d problems: SBL %.3f s, oracle %.3f s; as predicted %.3f s (gap %.2f); tail known %.3f s '
      '(gap %.2f); tail known, margin 2 %.3f s (gap %.2f)'
      % (len(problems), sbs, oracle, raw, gap(raw), tail, gap(tail), margin, gap(margin)))
