# A tour of every key of walksim teleop's keyboard (the arrows and the ROS layout), as a
# session: each press steps the target velocity, the command ramps to it; it ends standing.
duration: 40.0
teleop: {keys: ros}
events:
  - {t: 0.5, key: up}   # forward
  - {t: 1.5, key: up}
  - {t: 1.7, key: i}   # forward
  - {t: 2.7, key: left}   # turn left
  - {t: 3.7, key: right}   # turn right
  - {t: 4.7, key: j}   # turn left
  - {t: 5.7, key: l}   # turn right
  - {t: 6.7, key: u}   # forward while turning left
  - {t: 7.7, key: o}   # forward while turning right
  - {t: 8.7, key: q}   # all speeds 10% up
  - {t: 9.7, key: z}   # all speeds 10% down
  - {t: 10.7, key: w}   # linear up
  - {t: 11.7, key: x}   # linear down
  - {t: 12.7, key: e}   # angular up
  - {t: 13.7, key: c}   # angular down
  - {t: 14.7, key: J}   # sideways left
  - {t: 15.7, key: L}   # sideways right
  - {t: 16.7, key: U}   # forward and left
  - {t: 17.7, key: O}   # forward and right
  - {t: 18.7, key: k}   # stop
  - {t: 19.7, key: down}   # back
  - {t: 20.7, key: up}
  - {t: 20.9, key: ','}   # back
  - {t: 21.9, key: i}
  - {t: 22.1, key: m}   # back while turning right
  - {t: 23.1, key: '.'}   # back while turning left
  - {t: 24.1, key: M}   # back and left
  - {t: 25.1, key: '>'}   # back and right
  - {t: 26.1, key: '<'}   # back
  - {t: 27.1, key: I}   # forward
  - {t: 28.1, key: space}   # stop
  - {t: 30.1, key: {name: i, hold: 0.3}}   # held: auto-repeated
  - {t: 34.1, key: space}   # stop, and stand
