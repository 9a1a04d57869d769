UPDATE runs SET cpu_s = 'fast';
UPDATE runs SET timeout_s = 2 WHERE planner = 'PRM';
