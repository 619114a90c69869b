# The push-survival map on the robot's own estimate (the state estimator measuring the push, as
# by default) with the walker fed the measured CoM (--com-feedback): the README's best walker
# on the estimate. 408 runs in physics.
#   walksim sweep assets/sweeps/push-map-feedback.yaml
session: ../sessions/paper-fig4-slow.yaml
state: estimated
com_feedback: true
push: {step: 7, duration: 0.1, link: torso}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
