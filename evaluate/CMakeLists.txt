# actsee::evaluate: reports and pictures (OpenCV stays PRIVATE here).
actsee_add_library(evaluate SOURCES
  scene_picture.cc
  stats.cc
  confusion_report.cc
  position_report.cc
  table_calibration.cc
  plot.cc
  report_directory.cc
  report_files.cc
  dataset_reports.cc
  table_one.cc
  table_one_files.cc
  table_one_shards.cc
  despot_settings.cc
  episode_ends.cc
  posterior_calibration.cc
  loop_table_check.cc
  PUBLIC actsee::core actsee::planner
  PRIVATE actsee::models actsee::datagen fmt::fmt Threads::Threads
    opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
target_include_directories(actsee_evaluate SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

if(ACTSEE_INSTALL)
  actsee_install_component(evaluate TARGETS actsee_evaluate HEADER_DIRS evaluate
    REQUIRES core planner models datagen
    DEPENDENCIES Threads "nlohmann_json 3" "OpenCV COMPONENTS core imgproc imgcodecs")
endif()
