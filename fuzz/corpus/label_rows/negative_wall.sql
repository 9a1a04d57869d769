UPDATE runs SET wall_s = -1 WHERE run_index = 1;
