# The push-survival map on the robot's own estimate (push-map-estimated.yaml) with the walker
# planning from its own CoM state (com_feedback: false, --no-com-feedback): the push reaches it
# only through the measured soles and the DCM stabiliser. 408 runs in physics.
#   walksim sweep assets/sweeps/push-map-estimated-no-feedback.yaml
session: ../sessions/paper-fig4-slow.yaml
state: estimated
com_feedback: false
push: {step: 7, duration: 0.1, link: torso}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
