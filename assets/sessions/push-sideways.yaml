# Issue acceptance: a 50 N push for 0.1 s on the trunk (0.8525 N per kg of the robot: 50 N on our
# 58.65 kg humanoid, 4.5 N on a 5.3 kg one), sideways, at mid right single support
# (3.10-3.20 s of a 0.8 s step cycle) while walking at 0.2 m/s; then the robot stops.
duration: 8.0
events:
  - {t: 0.0, set: {vx: 0.2}}
  - {t: 3.1, push: {force_per_kg: [0, 0.8525, 0], duration: 0.1}}
  - {t: 5.0, stop: {}}
