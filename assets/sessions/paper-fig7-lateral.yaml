# Paper §VII, Fig. 7: sideways at 0.1 m/s to the left (two steps of the placement
# polygon move the robot at most 0.2 m sideways: 0.125 m/s); because of the lateral sway only the
# mean lateral speed can follow the reference.
duration: 10.0
events:
  - {t: 0.0, set: {vy: 0.1}}
