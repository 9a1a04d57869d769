UPDATE meta SET value = 'soon' WHERE key = 'timeout_s';
