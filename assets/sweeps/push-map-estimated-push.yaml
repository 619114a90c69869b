# The push-survival map on the robot's own estimate (push-map-estimated.yaml) with the state
# estimator measuring the push (the robot description's sensors.push_time: 0.02; off by
# default, README): 8 x 17 x 3 = 408 runs in physics.
#   walksim sweep assets/sweeps/push-map-estimated-push.yaml --out out/push-map-estimated-push
session: ../sessions/paper-fig4-slow.yaml
state: estimated
push: {step: 7, duration: 0.1, link: torso}
fixed: {robot.sensors.push_time: 0.02}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
