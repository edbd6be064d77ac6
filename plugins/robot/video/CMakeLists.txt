# robot_driver.video: a plain RGB video or a folder of frames (OpenCV stays inside).
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio)
if(NOT OpenCV_FOUND)
  message(STATUS "plugins/robot/video: skipped (needs libopencv-dev)")
  return()
endif()
bcse_add_plugin(bcse_robot_video SOURCES video_plugin.cpp video_driver.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(robot_video_driver_test PLUGIN bcse_robot_video SOURCES video_driver_test.cpp)
endif()
