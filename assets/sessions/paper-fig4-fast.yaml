# Paper §VII, Fig. 4 (right): forward at 0.6 m/s, beyond what the foot-placement polygon
# allows with 0.8 s steps: the speed saturates while every constraint still holds.
duration: 10.0
events:
  - {t: 0.0, set: {vx: 0.6}}
