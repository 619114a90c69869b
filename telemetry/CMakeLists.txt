# The sinks of the simulation loop (trace, footsteps, plots, run summary, QP dump, progress
# line) and what they draw with.
add_library(telemetry STATIC
  csv_writer.cc
  qp_dump.cc
  plots.cc
  trace_sink.cc
  footsteps_sink.cc
  plot_sink.cc
  run_summary.cc
  progress_line.cc
)
target_include_directories(telemetry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(telemetry PUBLIC walker sim nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(telemetry PRIVATE ${OpenCV_INCLUDE_DIRS})
