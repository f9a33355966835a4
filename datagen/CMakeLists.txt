# actsee::datagen: scene sampler, renderer, sensor model, segmentation (PCL),
# features (OpenCV) and the HDF5 dataset writer/reader. Every heavy
# dependency is PRIVATE: datagen's headers show std, Eigen and core only.
# PCL: only the components used (never ${PCL_LIBRARIES}, DESIGN.md 11).
add_library(actsee_datagen
  config.cc
  coverage.cc
  dataset_io.cc
  features.cc
  generator.cc
  hdf5_file.cc
  renderer.cc
  scene_images.cc
  scene_sampler.cc
  segmentation.cc
  sensor_model.cc
)
add_library(actsee::datagen ALIAS actsee_datagen)
target_include_directories(actsee_datagen PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(actsee_datagen SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
target_link_libraries(actsee_datagen
  PUBLIC actsee::core
  PRIVATE actsee::hdf5 actsee::core_yaml nlohmann_json::nlohmann_json Threads::Threads
          opencv_core opencv_imgproc opencv_imgcodecs
          pcl_common pcl_search pcl_kdtree pcl_filters pcl_sample_consensus pcl_segmentation)
actsee_set_warnings(actsee_datagen)
