# actsee::evaluate: reports and pictures (OpenCV stays PRIVATE here).
add_library(actsee_evaluate scene_picture.cc)
add_library(actsee::evaluate ALIAS actsee_evaluate)
target_link_libraries(actsee_evaluate
  PUBLIC actsee::core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(actsee_evaluate SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
actsee_set_warnings(actsee_evaluate)
