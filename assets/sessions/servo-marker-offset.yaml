# The visual servo: a marker 4 m away, 30 degrees to the left, turned 45 degrees from facing
# the robot; the goal, 1 m in front of it along where it looks, is off to the side: the robot
# walks there sideways and turning, keeping the marker in view.
duration: 25.0
world:
  markers:
    - {id: 3, size: 0.3, pose: [3.4641, 2.0, 1.4, 165]}
servo: {marker: 3, goal: {distance: 1.0}}
