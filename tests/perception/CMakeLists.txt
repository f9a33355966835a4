# Tests of perception in the loop (perception/), mirroring its files.
actsee_add_test(perception_observer_test SOURCES observer_test.cc
  LIBS actsee::perception actsee::core_yaml opencv_core opencv_imgcodecs)
target_include_directories(perception_observer_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The paper's test case 2 (planner's scenarios/ once merged; a fixture until then).
target_compile_definitions(perception_observer_test PRIVATE
  ACTSEE_CASE2_SCENARIO="tests/perception/case2.yaml")
