actsee_add_test(evaluate_stats_test SOURCES stats_test.cc LIBS actsee::evaluate)
actsee_add_test(evaluate_confusion_report_test SOURCES confusion_report_test.cc LIBS actsee::evaluate)
actsee_add_test(evaluate_position_report_test SOURCES position_report_test.cc LIBS actsee::evaluate)
actsee_add_test(evaluate_table_calibration_test SOURCES table_calibration_test.cc LIBS actsee::evaluate)
actsee_add_test(evaluate_plot_test SOURCES plot_test.cc LIBS actsee::evaluate opencv_core opencv_imgcodecs)
target_include_directories(evaluate_plot_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
actsee_add_test(evaluate_posterior_calibration_test
  SOURCES posterior_calibration_test.cc posterior_objects_test.cc
  LIBS actsee::evaluate nlohmann_json::nlohmann_json)
actsee_add_test(evaluate_report_files_test SOURCES report_files_test.cc report_directory_test.cc
  LIBS actsee::evaluate nlohmann_json::nlohmann_json)
actsee_add_test(evaluate_commands_test SOURCES evaluate_commands_test.cc
  LIBS actsee::models actsee::datagen actsee::tables nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(evaluate_commands_test actsee)
actsee_add_test(evaluate_table_one_test SOURCES table_one_test.cc
  LIBS actsee::evaluate actsee::core_yaml nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(evaluate_table_one_test actsee)
actsee_add_test(evaluate_entry_points_test SOURCES entry_points_test.cc
  LIBS actsee::evaluate actsee::core_yaml nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(evaluate_entry_points_test actsee)
actsee_add_test(evaluate_replay_test SOURCES replay_test.cc
  LIBS actsee::evaluate nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(evaluate_replay_test actsee)
actsee_add_test(evaluate_table_one_shards_test SOURCES table_one_shards_test.cc
  LIBS actsee::evaluate nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(evaluate_table_one_shards_test actsee)
actsee_add_test(evaluate_loop_table_check_test SOURCES loop_table_check_test.cc
  LIBS actsee::evaluate nlohmann_json::nlohmann_json)
actsee_add_test(evaluate_loop_table_far_test SOURCES loop_table_far_test.cc
  LIBS actsee::evaluate nlohmann_json::nlohmann_json)
