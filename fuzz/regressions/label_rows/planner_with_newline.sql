UPDATE runs SET planner = 'RRT' || char(10) || 'x'
