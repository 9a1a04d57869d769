DELETE FROM problems WHERE rowid IN (SELECT rowid FROM problems LIMIT 1);
