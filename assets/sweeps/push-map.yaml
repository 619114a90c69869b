# The push-survival map: our humanoid walking forward at 0.2 m/s (paper Fig. 4, slow) is
# pushed once on the trunk for 0.1 s during footstep 7 (its single support 4.4-5.1 s: the
# start, middle or end of it), from every direction (0 = forward, 90 = to the left), with
# impulses of 0 to 40 N s; it walks on to 10 s. 8 x 17 x 3 = 408 runs in physics, the controller
# and the walker (fed the measured CoM, the default) on the simulator's state
# (push-map-estimated.yaml: on the robot's own estimate, the default).
#   walksim sweep assets/sweeps/push-map.yaml          (or ./scripts/push-map.sh: the map and table)
session: ../sessions/paper-fig4-slow.yaml
state: truth
push: {step: 7, duration: 0.1, link: torso}
axes:
  - {name: push.direction, from: 0, to: 315, step: 45}
  - {name: push.impulse, from: 0, to: 40, step: 2.5}
  - {name: push.phase, values: [0, 0.5, 1]}
