add_library(walksim_app STATIC
  session.cc
  config.cc
  open_loop_run.cc
)
target_include_directories(walksim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walksim_app PUBLIC walker telemetry yaml-cpp nlohmann_json::nlohmann_json)

add_executable(walksim main.cc)
target_link_libraries(walksim PRIVATE walksim_app CLI11::CLI11)
