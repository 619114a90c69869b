# The visual servo: a marker 3 m straight ahead, 1.2 m up, facing the robot; the robot walks
# by its head camera alone until its feet are centred 1 m in front of it, facing it, and stops.
duration: 25.0
world:
  markers:
    - {id: 7, size: 0.3, pose: [3.0, 0.0, 1.4, 180]}
servo: {marker: 7, goal: {distance: 1.0}}
