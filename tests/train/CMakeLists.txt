actsee_add_test(train_svm_grid_search_test SOURCES svm_grid_search_test.cc
  LIBS actsee::train opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json)
actsee_add_test(train_svm_training_test SOURCES svm_training_test.cc
  LIBS actsee::train nlohmann_json::nlohmann_json)
actsee_add_test(train_position_training_test SOURCES position_training_test.cc
  LIBS actsee::train nlohmann_json::nlohmann_json)
actsee_add_test(train_cli_test SOURCES train_cli_test.cc
  LIBS actsee::train actsee::datagen nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(train_cli_test actsee)
actsee_add_test(train_out_of_fold_test SOURCES out_of_fold_test.cc LIBS actsee::train)
actsee_add_test(train_model_directory_test SOURCES model_directory_test.cc
  LIBS actsee::train actsee::tables nlohmann_json::nlohmann_json)
