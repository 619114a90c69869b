# Paper §VII, Fig. 5: rotation references that the feet's angle limits cannot follow. First
# a moderate turn (the feet lag behind the trunk, limited in rate and in the angle between
# them), then a fast one: the foot-to-trunk angle limit binds and the trunk turns slower
# than asked.
duration: 12.0
events:
  - {t: 0.0, set: {vx: 0.1, wz: 0.4}}
  - {t: 4.0, set: {wz: -1.0}}
  - {t: 9.0, stop: {}}
