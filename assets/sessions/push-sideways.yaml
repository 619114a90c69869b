# Issue acceptance: a 50 N push for 0.1 s on the trunk, sideways, at mid right single support
# (3.10-3.20 s of a 0.8 s step cycle) while walking at 0.2 m/s; then the robot stops.
duration: 8.0
events:
  - {t: 0.0, set: {vx: 0.2}}
  - {t: 3.1, push: {force: [0, 50, 0], duration: 0.1}}
  - {t: 5.0, stop: {}}
