# Paper §VII, Fig. 6: only a rotation is asked; the robot turns around itself, its CoM
# kept in place.
duration: 12.0
events:
  - {t: 0.0, set: {wz: 0.3}}
  - {t: 10.0, stop: {}}
