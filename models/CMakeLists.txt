# actsee::models: ColourSvm (libsvm) and PositionRegressor (OpenCV ml), with
# the model directory they are saved in. libsvm and OpenCV stay PRIVATE: no
# type of theirs appears in a models/ header (DESIGN.md section 2).
add_library(actsee_models
  colour_svm.cc
  colour_svm_io.cc
  manifest.cc
  position_regressor.cc
)
add_library(actsee::models ALIAS actsee_models)
target_include_directories(actsee_models PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(actsee_models
  PUBLIC actsee::core actsee::datagen
  PRIVATE actsee::libsvm ${OpenCV_LIBS} nlohmann_json::nlohmann_json fmt::fmt)
actsee_set_warnings(actsee_models)
