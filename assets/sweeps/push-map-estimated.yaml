# The push-survival map of push-map.yaml with the robot on its own state estimate (--state
# estimated, the default: the controller and the walker on the estimator's state from the IMU,
# the encoders and the soles' force sensors, the push measured). 8 x 17 x 3 = 408 runs in physics.
#   walksim sweep assets/sweeps/push-map-estimated.yaml
session: ../sessions/paper-fig4-slow.yaml
state: estimated
push: {step: 7, duration: 0.1, link: torso}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
