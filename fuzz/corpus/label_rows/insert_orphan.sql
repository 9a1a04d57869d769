INSERT INTO runs VALUES('x','RRT',0,1,1,0.5,0.5,3,'exact',1.0);
