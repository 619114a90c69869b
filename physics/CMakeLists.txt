# The humanoid in Bullet (double precision): a floating-base btMultiBody built from the
# walker's RobotModel, a torque PD joint servo, sensors and pushes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

find_package(assimp REQUIRED)

add_library(physics STATIC humanoid.cc mesh.cc collision_shapes.cc)
target_include_directories(physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(physics PUBLIC walker PkgConfig::BULLET assimp::assimp)
