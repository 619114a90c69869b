add_library(walksim_app STATIC
  session.cc
  run.cc
  run_options.cc
  robot_info.cc
  render.cc
  outputs.cc
  terminal.cc
  teleop.cc
  diff.cc
  signals.cc
  sweep_spec.cc
  sweep.cc
  plot_sweep.cc
)
target_compile_definitions(walksim_app PUBLIC WALKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(walksim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walksim_app PUBLIC sim telemetry yaml-cpp nlohmann_json::nlohmann_json)

add_executable(walksim main.cc)
target_link_libraries(walksim PRIVATE walksim_app CLI11::CLI11)
