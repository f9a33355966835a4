# actsee::datagen: scene sampler, renderer, sensor model, segmentation (PCL),
# features (OpenCV) and the HDF5 dataset writer/reader. Every heavy
# dependency is PRIVATE: datagen's headers show std, Eigen and core only.
add_library(actsee_datagen
  dataset_io.cc
  hdf5_file.cc
)
add_library(actsee::datagen ALIAS actsee_datagen)
target_include_directories(actsee_datagen PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(actsee_datagen
  PUBLIC actsee::core
  PRIVATE actsee::hdf5 actsee::core_yaml nlohmann_json::nlohmann_json Threads::Threads)
actsee_set_warnings(actsee_datagen)
