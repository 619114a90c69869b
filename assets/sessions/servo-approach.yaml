# A visual servo walking to a goal 3 m ahead and 1 m to the left, with the small repeated
# heading and lateral corrections such a loop makes, as keyboard presses (the keys of
# walksim teleop's ROS layout): turn towards the goal, walk, correct, stop there facing it.
duration: 22.0
teleop: {keys: ros}
events:
  - {t: 0.5, key: j}      # the goal is 18 degrees to the left: turn towards it
  - {t: 0.6, key: j}
  - {t: 2.0, key: l}      # facing it: stop turning
  - {t: 2.1, key: l}
  - {t: 2.2, key: i}      # and walk to it
  - {t: 2.3, key: i}
  - {t: 2.4, key: i}
  - {t: 2.5, key: i}
  - {t: 5.0, key: 'j'}   # correction
  - {t: 5.6, key: 'l'}
  - {t: 7.5, key: 'L'}   # correction
  - {t: 8.1, key: 'J'}
  - {t: 10.0, key: 'l'}   # correction
  - {t: 10.6, key: 'j'}
  - {t: 12.5, key: 'J'}   # correction
  - {t: 13.1, key: 'L'}
  - {t: 15.0, key: 'j'}   # correction
  - {t: 15.6, key: 'l'}
  - {t: 18.0, key: k}     # there: stop
