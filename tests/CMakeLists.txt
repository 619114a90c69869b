find_package(GTest REQUIRED)
include(GoogleTest)

function(walksim_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE walksim_app GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WALKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             WALKSIM_BINARY="$<TARGET_FILE:walksim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

walksim_test(qp_solver_test)
walksim_test(jerk_integration_test)
walksim_test(support_fsm_test)
walksim_test(walker_properties_test)
walksim_test(session_config_test)
walksim_test(cli_test)
add_dependencies(cli_test walksim)

find_package(benchmark REQUIRED)
add_executable(bench_mpc bench_mpc.cc)
target_link_libraries(bench_mpc PRIVATE walker benchmark::benchmark)
walksim_test(allocation_test)
