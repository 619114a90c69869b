# Paper §VII, Fig. 4 (middle): forward at 0.35 m/s; successive soles no longer overlap
# along x, so the speed oscillates around the right mean.
duration: 10.0
events:
  - {t: 0.0, set: {vx: 0.35}}
