UPDATE runs SET run_index = -1 WHERE run_index = 0;
