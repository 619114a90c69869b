find_package(GTest REQUIRED)
include(GoogleTest)

# walksim_test(NAME LIBRARY [slow]): a test links the one library it tests (and what that
# library links); slow, the tests that run the walksim binary (end to end, in their own
# processes); the rest run in-process (ctest -LE slow: those alone).
function(walksim_test name library)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WALKSIM_BINARY="$<TARGET_FILE:walksim>"
                                             WALKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(label unit)
  if(ARGV2)
    set(label ${ARGV2})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${label})
endfunction()

walksim_test(qp_solver_test walker_mpc)
walksim_test(jerk_integration_test walker_mpc)
walksim_test(polygon_test walker_mpc)
walksim_test(support_fsm_test walker_mpc)
walksim_test(walker_properties_test walksim_app)
walksim_test(session_config_test walksim_app)
walksim_test(serve_api_test walksim_app)
walksim_test(servo_test walksim_app slow)
add_dependencies(servo_test walksim)
walksim_test(cli_test walksim_app slow)
add_dependencies(cli_test walksim)

find_package(benchmark REQUIRED)
add_executable(bench_mpc bench_mpc.cc)
target_link_libraries(bench_mpc PRIVATE walksim_app benchmark::benchmark)  # (sessions; WALKSIM_SOURCE_DIR)
# (it counts allocations by standing in for malloc, which the sanitizers own)
if(NOT WALKSIM_SANITIZE)
  walksim_test(allocation_test sim)
endif()
walksim_test(robot_model_test walker_robot)
walksim_test(physics_test physics)
walksim_test(ik_test walker_robot)
walksim_test(closed_loop_test walker_control)
walksim_test(static_torques_test physics)
walksim_test(controller_test walker_control)
walksim_test(simulation_test walksim_app)
walksim_test(driver_test walksim_app)
walksim_test(sinks_test telemetry)
walksim_test(trace_schema_test telemetry)
walksim_test(timing_stats_test telemetry)
walksim_test(png_test telemetry)
walksim_test(vision_test vision)
target_link_libraries(vision_test PRIVATE telemetry)  # renders the frames it reads
walksim_test(state_estimator_test sim)
walksim_test(swing_trajectory_test walker_mpc)
target_include_directories(sinks_test PRIVATE ${OpenCV_INCLUDE_DIRS})
add_executable(bench_render bench_render.cc)
target_link_libraries(bench_render PRIVATE walksim_app benchmark::benchmark opencv_videoio)
walksim_test(render_test walksim_app slow)
target_link_libraries(render_test PRIVATE opencv_videoio)  # reads the videos back
add_dependencies(render_test walksim)
walksim_test(figures_test walksim_app slow)
add_dependencies(figures_test walksim)
target_include_directories(figures_test PRIVATE ${OpenCV_INCLUDE_DIRS})
walksim_test(teleop_test walksim_app slow)
add_dependencies(teleop_test walksim)
walksim_test(robustness_test walksim_app slow)
add_executable(bench_robustness bench_robustness.cc)
target_link_libraries(bench_robustness PRIVATE walksim_app benchmark::benchmark)
target_include_directories(bench_robustness PRIVATE ${PROJECT_SOURCE_DIR})
walksim_test(golden_test walksim_app slow)
add_dependencies(golden_test walksim)
walksim_test(sweep_test walksim_app slow)
add_dependencies(sweep_test walksim)
target_include_directories(sweep_test PRIVATE ${OpenCV_INCLUDE_DIRS})
# a one-node Slurm on this machine (root, slurm-wlm and munge: skipped otherwise)
add_test(NAME SlurmSweep.AOneNodeClusterGivesTheLocalSweepsResults
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/slurm_sweep_test.sh $<TARGET_FILE:walksim>)
set_tests_properties(SlurmSweep.AOneNodeClusterGivesTheLocalSweepsResults PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS slow)
# the folders' layers: each includes only its own headers and those below it
add_test(NAME Layers.EachFolderIncludesOnlyItsOwnHeadersAndThoseBelowIt
         COMMAND ${PROJECT_SOURCE_DIR}/tests/layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Layers.EachFolderIncludesOnlyItsOwnHeadersAndThoseBelowIt PROPERTIES LABELS unit)
# `walksim serve` from outside: a Python client through the WebSocket API alone (Debian's
# python3-websockets), and the browser console in Debian's chromium, headless, driven by
# npm's puppeteer-core (tests/serve/node_modules: scripts/install-deps.sh installs both)
add_test(NAME Serve.APythonClientWalksTheRobotThroughTheApiAloneAndTheDoorHolds
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/serve/api_client_test.py $<TARGET_FILE:walksim>
                 ${CMAKE_CURRENT_BINARY_DIR}/serve-api)
add_test(NAME Serve.AHeadlessChromiumDrivesTheConsoleWithKeysAGamepadAndAPushButton
         COMMAND node ${PROJECT_SOURCE_DIR}/tests/serve/console_test.js $<TARGET_FILE:walksim>
                 ${CMAKE_CURRENT_BINARY_DIR}/serve-console)
set_tests_properties(Serve.APythonClientWalksTheRobotThroughTheApiAloneAndTheDoorHolds
                     Serve.AHeadlessChromiumDrivesTheConsoleWithKeysAGamepadAndAPushButton
                     PROPERTIES TIMEOUT 300 LABELS slow)
