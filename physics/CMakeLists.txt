# The humanoid in Bullet (double precision): a floating-base btMultiBody built from the
# walker's RobotModel, a torque PD joint servo, sensors and pushes.
add_library(physics STATIC humanoid.cc)
target_include_directories(physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(physics PUBLIC walker_robot PkgConfig::BULLET)
