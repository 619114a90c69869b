# walksim_small: a NAO-sized humanoid of other proportions than ours (0.6 m, 5.3 kg: legs 0.85 as
# long for its size, longer and wider feet, wider hips, a bigger head; scripts/make_robot.py
# writes its URDF). This is the starter description `walksim robot-info walksim_small.urdf
# --describe` wrote, its servo and contact lines taken out (without them it gets the same
# numbers, the defaults for its mass) and its head camera named.
urdf: walksim_small.urdf
trunk: pelvis
camera: camera
feet:
  left:  {link: l_foot, sole_length: 0.1232, sole_width: 0.0672, sole_center: [0, 0, -0.042]}
  right: {link: r_foot, sole_length: 0.1232, sole_width: 0.0672, sole_center: [0, 0, -0.042]}
postures:
  half_sitting:   # knees bent, sole and trunk level (joints not named are 0)
    l_ankle_pitch: -0.45
    l_knee: 0.9
    l_hip_pitch: -0.45
    r_ankle_pitch: -0.45
    r_knee: 0.9
    r_hip_pitch: -0.45
