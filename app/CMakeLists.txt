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
  serve_api.cc
  web_server.cc
  serve.cc
  visual_servo.cc
  ${CMAKE_CURRENT_BINARY_DIR}/console_files.cc
)
# The browser console's files, built into the binary (app/console_files.h).
set(CONSOLE_FILES console/index.html console/console.js console/console.css)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/console_files.cc
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/console -DOUT=${CMAKE_CURRENT_BINARY_DIR}/console_files.cc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/console/embed.cmake
  DEPENDS ${CONSOLE_FILES} console/embed.cmake
  COMMENT "Embedding the browser console")
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
target_compile_definitions(walksim_app PUBLIC WALKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(walksim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(walksim_app PUBLIC sim telemetry vision yaml-cpp nlohmann_json::nlohmann_json Boost::headers Threads::Threads)

add_executable(walksim main.cc)
target_link_libraries(walksim PRIVATE walksim_app CLI11::CLI11)
