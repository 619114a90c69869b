# The visual servo losing its marker: walking to a marker 4 m ahead (a little to the left,
# turned 5 degrees), a tall box slides across the line of sight (it hides the marker from 1.5
# to 2.5 s). The servo turns towards where it last saw the marker, finds it again once the box
# has passed, and walks on to the goal 1 m in front of it.
duration: 25.0
world:
  markers:
    - {id: 11, size: 0.3, pose: [4.0, 0.3, 1.4, 185]}
  boxes:
    - {size: [0.5, 0.5, 2.2], pose: [2.6, 1.4, 1.1, 0], velocity: [0, -0.6]}
servo: {marker: 11, goal: {distance: 1.0}}
