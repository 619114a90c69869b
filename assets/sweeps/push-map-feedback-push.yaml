# The push-survival map on the robot's own estimate with the walker fed the measured CoM
# (--com-feedback) and the state estimator measuring the push (the robot description's
# sensors.push_time: 0.02): the README's best walker on the estimate. 408 runs in physics.
#   walksim sweep assets/sweeps/push-map-feedback-push.yaml
session: ../sessions/paper-fig4-slow.yaml
state: estimated
com_feedback: true
push: {step: 7, duration: 0.1, link: torso}
fixed: {robot.sensors.push_time: 0.02}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
