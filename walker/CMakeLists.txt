# The walker, as three libraries, each in its folder:
#   mpc/     the paper's pattern generator: pure math on Eigen (no clock, no robot, no files)
#   robot/   the robot: its model and kinematics (URDF through urdfdom), IK, static torques,
#            meshes (assimp) and collision shapes, and its description with its one YAML
#            reader and writer, adaptToRobot
#   control/ the controller: walker plan -> IK -> servo targets, the DCM stabiliser, the foot
#            feedback
# No OpenCV or GL here, and of Bullet only its convex hull computer (LinearMath).
add_library(walker_mpc STATIC
  mpc/jerk_integration.cc
  mpc/support_fsm.cc
  mpc/cop_constraints.cc
  mpc/foot_placement.cc
  mpc/orientation_preview.cc
  mpc/translation_qp.cc
  mpc/qp_solver.cc
  mpc/swing_trajectory.cc
  mpc/pattern_generator.cc
  mpc/params.cc
)
target_include_directories(walker_mpc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walker_mpc PUBLIC Eigen3::Eigen)

find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET GLOBAL bullet-float64)
add_library(walker_robot STATIC
  robot/robot_model.cc
  robot/ik.cc
  robot/static_torques.cc
  robot/mesh.cc
  robot/collision_shapes.cc
  robot/robot_description.cc
  robot/params_reader.cc
  robot/description_reader.cc
  robot/description_writer.cc
)
target_include_directories(walker_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(walker_robot PRIVATE WALKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(walker_robot PUBLIC walker_mpc urdfdom::urdfdom_model console_bridge::console_bridge
  assimp::assimp yaml-cpp nlohmann_json::nlohmann_json PkgConfig::BULLET)

add_library(walker_control STATIC control/controller.cc control/state_estimator.cc)
target_include_directories(walker_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walker_control PUBLIC walker_robot walker_mpc)
