# The simulation loop: the simulated robot, its controller (walker reference -> servo targets)
# and the Simulation that steps them with the walker, one control tick at a time.
add_library(sim STATIC
  robot_description.cc
  robot.cc
  controller.cc
  simulation.cc
  teleop.cc
  driver.cc
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC walker physics nlohmann_json::nlohmann_json)
