# The sinks of the simulation loop (trace, footsteps, plots, run summary, QP dump, progress
# line, timings, video) and what they draw with: OpenCV (core and imgproc; PNG by libpng; the
# video encoder and the window in a module of their own), and a headless OpenGL 3.3 renderer
# through EGL (render/) with meshes read by assimp.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)

add_library(telemetry STATIC
  csv_writer.cc
  qp_dump.cc
  plots.cc
  heat_map.cc
  trace_schema.cc
  trace_sink.cc
  footsteps_sink.cc
  plot_sink.cc
  fall_leads.cc
  run_summary.cc
  timing_stats.cc
  progress_line.cc
  trace_reader.cc
  trace_diff.cc
  frame_reader.cc
  figures.cc
  png.cc
  media.cc
  video.cc
  live_window.cc
  render/camera.cc
  render/gl_context.cc
  render/scene.cc
  render/robot_visuals.cc
  render/overlay.cc
  render/frame_renderer.cc
)
target_include_directories(telemetry PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(telemetry PUBLIC ${OpenCV_INCLUDE_DIRS})
find_package(PNG REQUIRED)
target_link_libraries(telemetry PUBLIC sim nlohmann_json::nlohmann_json
  opencv_core opencv_imgproc opencv_aruco PNG::PNG ${CMAKE_DL_LIBS}
  OpenGL::OpenGL OpenGL::EGL assimp::assimp Threads::Threads)

# The H.264 encoder and the live window (OpenCV's videoio and highgui) as a module loaded only
# when a run asks for them (telemetry/media.h), put beside the walksim binary.
add_library(walksim_media MODULE media/opencv_media.cc)
target_include_directories(walksim_media PRIVATE ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(walksim_media PRIVATE opencv_core opencv_imgcodecs opencv_videoio opencv_highgui)
set_target_properties(walksim_media PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
add_dependencies(telemetry walksim_media)
set_source_files_properties(media.cc PROPERTIES
  COMPILE_DEFINITIONS WALKSIM_MEDIA_MODULE="${PROJECT_BINARY_DIR}/app/libwalksim_media.so")
