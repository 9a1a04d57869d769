UPDATE runs SET cpu_s = 1e300
UPDATE runs SET wall_s = 1e300, status = 'timeout', solved = 0
