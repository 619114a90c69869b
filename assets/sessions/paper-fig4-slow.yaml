# Paper §VII, Fig. 4 (left): forward at 0.2 m/s, tracked exactly once walking.
duration: 10.0
events:
  - {t: 0.0, set: {vx: 0.2}}
