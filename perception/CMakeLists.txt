# actsee::perception: perception in the loop on top of datagen
# (render, noise, segment, features), models (SVM, regressor) and planner
# (model, belief, Hungarian). Kept out of planner/, which stays std + core.
actsee_add_library(perception SOURCES
  episode_picture.cc
  observer.cc
  perception_source.cc
  PUBLIC actsee::core actsee::datagen actsee::models actsee::planner
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs fmt::fmt)
target_include_directories(actsee_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

if(ACTSEE_INSTALL)
  actsee_install_component(perception TARGETS actsee_perception HEADER_DIRS perception
    REQUIRES core datagen models planner DEPENDENCIES fmt "OpenCV COMPONENTS core imgproc imgcodecs")
endif()
