# The push-survival map of push-map-estimated.yaml (the walker fed the measured CoM, the
# default) with the stabiliser's vertical strategy on (stabilizer: {max_lift: 0.04}, off by
# default): the README's best row on the truth (state: truth). 408 runs in physics.
#   walksim sweep assets/sweeps/push-map-lift.yaml
session: ../sessions/paper-fig4-slow.yaml
state: estimated
com_feedback: true
push: {step: 7, duration: 0.1, link: torso}
fixed: {robot.stabilizer.max_lift: 0.04}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
