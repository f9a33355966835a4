# actsee::train: the training drivers behind `actsee train svm|position`
# and the pipeline's train stage: cross-validated grid search,
# validation-split tree selection, reports.
actsee_add_library(train SOURCES
  grid_heatmap.cc
  model_directory.cc
  out_of_fold.cc
  position_training.cc
  svm_grid_search.cc
  svm_training.cc
  PUBLIC actsee::models actsee::datagen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

if(ACTSEE_INSTALL)
  actsee_install_component(train TARGETS actsee_train HEADER_DIRS train REQUIRES models datagen
    DEPENDENCIES Threads "nlohmann_json 3" fmt "OpenCV COMPONENTS core imgproc imgcodecs")
endif()
