# walksim_meshbot: which links play which part, and its half-sitting posture -- nothing else (the
# servo and contact are the defaults for its mass; the meshes are found through package.xml).
urdf: urdf/walksim_meshbot.urdf
trunk: torso
camera: camera
feet:
  left:  {link: l_foot, sole_length: 0.20, sole_width: 0.08, sole_center: [0, 0, -0.105]}
  right: {link: r_foot, sole_length: 0.20, sole_width: 0.08, sole_center: [0, 0, -0.105]}
postures:
  half_sitting:
    l_hip_pitch: -0.4991
    l_knee: 0.9038
    l_ankle_pitch: -0.4047
    r_hip_pitch: -0.4991
    r_knee: 0.9038
    r_ankle_pitch: -0.4047
    l_shoulder_roll: 0.1
    r_shoulder_roll: -0.1
    l_elbow: -0.3
    r_elbow: -0.3
