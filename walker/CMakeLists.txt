# The pattern generator: pure math on Eigen (no Bullet, OpenCV or GL here).
add_library(walker STATIC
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
)
target_include_directories(walker PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walker PUBLIC Eigen3::Eigen)
