# Tests of perception in the loop (perception/), mirroring its files.
actsee_add_test(perception_observer_test SOURCES observer_test.cc
  LIBS actsee::libsvm actsee::perception actsee::core_yaml opencv_core opencv_imgcodecs)
target_include_directories(perception_observer_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
actsee_add_test(perception_episode_picture_test SOURCES episode_picture_test.cc
  LIBS actsee::libsvm actsee::perception actsee::core_yaml opencv_core opencv_imgcodecs)
target_include_directories(perception_episode_picture_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
