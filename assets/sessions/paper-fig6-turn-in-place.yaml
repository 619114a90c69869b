# Paper §VII, Fig. 6: only a rotation is asked; the robot turns around itself, stepping in
# place, its CoM kept where it was (within the sway that stepping needs).
duration: 14.0
events:
  - {t: 0.0, set: {wz: 0.15}}
  - {t: 12.0, stop: {}}
