# The push-survival map on the robot's own estimate (push-map-estimated.yaml) with the state
# estimator blind to the push (the robot description's sensors.push_time: 0; 0.02 by default,
# README): its CoM predicted by the soles' forces alone. 8 x 17 x 3 = 408 runs in physics.
#   walksim sweep assets/sweeps/push-map-estimated-unmeasured.yaml --out out/push-map-estimated-unmeasured
session: ../sessions/paper-fig4-slow.yaml
state: estimated
push: {step: 7, duration: 0.1, link: torso}
fixed: {robot.sensors.push_time: 0}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
