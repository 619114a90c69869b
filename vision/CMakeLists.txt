# What the robot's camera sees: ArUco markers and their poses (OpenCV's aruco and calib3d).
add_library(vision STATIC marker_detector.cc)
target_include_directories(vision PUBLIC ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(vision PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_aruco opencv_calib3d)
