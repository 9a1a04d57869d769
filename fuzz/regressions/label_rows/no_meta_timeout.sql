DELETE FROM meta WHERE key = 'timeout_s'
