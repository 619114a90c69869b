# Zero references: the robot stands in double support.
duration: 30.0
events: []
