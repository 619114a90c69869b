# The pattern generator (pure math on Eigen) and the robot model (Eigen, urdfdom).
# No Bullet, OpenCV or GL here.
# The robot model (URDF through urdfdom): kinematics for the IK and the physics.
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)

add_library(walker STATIC
  robot_model.cc
  ik.cc
  jerk_integration.cc
  support_fsm.cc
  cop_constraints.cc
  foot_placement.cc
  orientation_preview.cc
  translation_qp.cc
  qp_solver.cc
  swing_trajectory.cc
  pattern_generator.cc
  params.cc
  static_torques.cc
)
target_include_directories(walker PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walker PUBLIC Eigen3::Eigen urdfdom::urdfdom_model console_bridge::console_bridge)
