# A small sweep for the tests: 3 speeds x 2 push directions, 3 s each in physics, a 5 N s push
# in the middle of footstep 3's single support.
session: ../../assets/sessions/paper-fig4-slow.yaml
fixed: {session.duration: 3, push.impulse: 5}
push: {step: 3, phase: 0.5, duration: 0.1}
axes:
  - {name: session.events.0.set.vx, values: [0.1, 0.2, 0.3]}
  - {name: push.direction, values: [0, 90]}
