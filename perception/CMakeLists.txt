# actsee::perception: perception in the loop (issue 8) on top of datagen
# (render, noise, segment, features), models (SVM, regressor) and planner
# (model, belief, Hungarian). Kept out of planner/, which stays std + core.
add_library(actsee_perception
  episode_picture.cc
  observer.cc
  perception_episode.cc)
add_library(actsee::perception ALIAS actsee_perception)
target_include_directories(actsee_perception PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(actsee_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(actsee_perception
  PUBLIC actsee::core actsee::datagen actsee::models actsee::planner
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs fmt::fmt)
actsee_set_warnings(actsee_perception)
