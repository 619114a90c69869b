# Our humanoid at 0.4 x its lengths and 0.09 x its masses (0.61 m, 5.3 kg): scripts/make_robot.py 0.4 0.09 small_biped,
# and this, the starter description `walksim robot-info small_biped.urdf --describe` wrote, unedited.
urdf: small_biped.urdf
trunk: pelvis
feet:
  left:  {link: l_foot, sole_length: 0.088, sole_width: 0.056, sole_center: [0, 0, -0.042]}
  right: {link: r_foot, sole_length: 0.088, sole_width: 0.056, sole_center: [0, 0, -0.042]}
postures:
  half_sitting:   # knees bent, sole and trunk level (joints not named are 0)
    l_ankle_pitch: -0.3
    l_knee: 0.6
    l_hip_pitch: -0.3
    r_ankle_pitch: -0.3
    r_knee: 0.6
    r_hip_pitch: -0.3
# servo and contact: without these sections a description gets the same, our humanoid's
# scaled by the mass (5.278 kg); edit them here
servo: {kp_leg: 1350, kd_leg: 5.4, kp_other: 27, kd_other: 0.54, motor_damping: 0.2}
contact: {friction: 1, stiffness: 1.8e+05, damping: 1800, spinning_friction: 0.01}
