UPDATE problems SET problem_id = problem_id || char(10) || 'x' WHERE rowid = 1
