# libFuzzer harnesses of the parsers: sessions, walker configs, robot descriptions.
foreach(name fuzz_session fuzz_config fuzz_robot)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE walksim_app)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
