UPDATE runs SET status = 'great';
