# The simulation loop: the simulated robot and the Simulation that steps it with the walker and
# its controller, one control tick at a time; the command sources and the one run loop, drive().
add_library(sim STATIC
  robot.cc
  sensors.cc
  simulation.cc
  teleop.cc
  driver.cc
  tick_record.cc
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC walker_control physics nlohmann_json::nlohmann_json)
