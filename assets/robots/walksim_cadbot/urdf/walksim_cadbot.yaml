# A starter description guessed by walksim robot-info from walksim_cadbot.urdf: check every line.
urdf: walksim_cadbot.urdf
trunk: pelvis
feet:
  left:  {link: l_foot, sole_length: 0.187, sole_width: 0.119, sole_center: [0, 0, -0.08925]}   # the bottom of its mesh's bounding box
  right: {link: r_foot, sole_length: 0.187, sole_width: 0.119, sole_center: [0, 0, -0.08925]}   # the bottom of its mesh's bounding box
postures:
  half_sitting:   # knees bent, sole and trunk level (joints not named are 0)
    l_ankle_pitch: -0.45
    l_knee: 0.9
    l_hip_pitch: -0.45
    r_ankle_pitch: -0.45
    r_knee: 0.9
    r_hip_pitch: -0.45
# servo and contact: without these sections a description gets the same, our humanoid's
# scaled by the mass (32.84 kg); edit them here
servo: {kp_leg: 8400, kd_leg: 33.6, kp_other: 168, kd_other: 3.36, motor_damping: 0.2}
contact: {friction: 1, stiffness: 1.12e+06, damping: 1.12e+04, spinning_friction: 0.03}
