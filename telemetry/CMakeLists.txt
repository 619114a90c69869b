add_library(telemetry STATIC
  csv_writer.cc
  qp_dump.cc
  plots.cc
)
target_include_directories(telemetry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(telemetry PUBLIC walker opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(telemetry PRIVATE ${OpenCV_INCLUDE_DIRS})
