# Paper §VII, Fig. 3: forward at 0.25 m/s; after 5 s the reference is turned 90 degrees to
# the right; from t = 10 s forward again with -pi/20 rad/s of rotation; at 17 s every
# reference is removed and the robot stops in double support, feet side by side.
duration: 20.0
events:
  - {t: 0.0,  set: {vx: 0.25, vy: 0.0, wz: 0.0}}
  - {t: 5.0,  set: {vx: 0.0, vy: -0.25}}
  - {t: 10.0, set: {vx: 0.25, vy: 0.0, wz: -0.15708}}
  - {t: 17.0, stop: {}}
