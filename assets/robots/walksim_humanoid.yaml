# Which links of walksim_humanoid.urdf play which part, and its named postures.
urdf: walksim_humanoid.urdf
trunk: torso
camera: camera
feet:
  left:  {link: l_foot, sole_length: 0.22, sole_width: 0.14, sole_center: [0, 0, -0.105]}
  right: {link: r_foot, sole_length: 0.22, sole_width: 0.14, sole_center: [0, 0, -0.105]}
postures:
  half_sitting:   # knees bent, CoM 0.81 m above the middle of the soles; joints not named are 0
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
servo:            # torque PD gains of the joint servo [Nm/rad, Nms/rad], and implicit damping
  kp_leg: 15000
  kd_leg: 60
  kp_other: 300
  kd_other: 6
  motor_damping: 0.2  # implicit damping (a velocity motor per leg joint solved with the contacts): no contact chatter
contact:          # the robot's contacts with the ground: a stiff rubber sole that resists spinning
  friction: 1.0
  stiffness: 2.0e6  # per contact point [N/m]: the standing robot sinks about 0.1 mm (0: rigid)
  damping: 2.0e4    # [Ns/m]
  spinning_friction: 0.03  # [m]: torque about the normal up to this times the sole's normal force (a 4.5 cm rubber patch: 2/3 mu a)
stabilizer:       # DCM stabiliser (walker/control/dcm_stabilizer.h); --no-stabilizer switches it off
  dcm_gain: 0.6
  velocity_filter: 0.01
  max_offset: 0.15  # [m]: a push of 20 N s and more needs more than 5 cm (the push map: +40 N s summed over its 24 cells)
  # max_lift: 0.04  # the vertical strategy, off: on the truth it survives more pushes, on the estimate fewer (README)
sensors:          # what the state estimator reads (walker/control/state_estimator.h): ideal, on the trunk
  push_time: 0.02   # the estimator measures the push, low-passed over this [s], and predicts the CoM by it (0: off)
