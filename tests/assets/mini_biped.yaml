urdf: mini_biped.urdf
trunk: hips
feet:
  left:  {link: left_sole_link, sole_length: 0.16, sole_width: 0.09, sole_center: [0.01, 0, -0.06]}
  right: {link: right_sole_link, sole_length: 0.16, sole_width: 0.09, sole_center: [0.01, 0, -0.06]}
postures:
  half_sitting: {left_hip_pitch: -0.3, left_knee_joint: 0.6, left_ankle_p: -0.3, right_hip_pitch: -0.3, right_knee_joint: 0.6, right_ankle_p: -0.3}
servo: {kp_leg: 500, kd_leg: 4}   # a 10 kg robot: gentler than the 58 kg defaults
