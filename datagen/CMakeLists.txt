# actsee::datagen: scene sampler, renderer, sensor model, segmentation (PCL),
# features (OpenCV) and the HDF5 dataset writer/reader. Every heavy
# dependency is PRIVATE: datagen's headers show std, Eigen and core only.
# PCL: only the components used (never ${PCL_LIBRARIES}, docs/design.md section 11).
actsee_add_library(datagen SOURCES
  config.cc
  coverage.cc
  dataset_io.cc
  dataset_read.cc
  feature_spec.cc
  features.cc
  generator.cc
  hdf5_file.cc
  renderer.cc
  scene_images.cc
  scene_sampler.cc
  segmentation.cc
  sensor_model.cc
  world_json.cc
  PUBLIC actsee::core
  PRIVATE actsee::hdf5 actsee::core_yaml nlohmann_json::nlohmann_json Threads::Threads
          opencv_core opencv_imgproc opencv_imgcodecs
          pcl_common pcl_search pcl_kdtree pcl_filters pcl_sample_consensus pcl_segmentation)
target_include_directories(actsee_datagen SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ASan builds: under __SANITIZE_ADDRESS__ Eigen switches to its own aligned
# allocator, while Debian's PCL (built without ASan) frees Eigen storage with
# free(): the mix is an invalid free. Keep glibc's malloc (16-byte aligned on
# x86_64) on both sides.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  target_compile_definitions(actsee_datagen PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# The installed package's datagen component (cmake/ActseeInstall.cmake); the
# HDF5 headers of the reader's and writer's internals are not installed.
if(ACTSEE_INSTALL)
  actsee_install_component(datagen TARGETS actsee_datagen HEADER_DIRS datagen
    PRIVATE_HEADERS datagen/hdf5_file.h datagen/dataset_file.h datagen/dataset_schema.h
    REQUIRES core yaml
    DEPENDENCIES Threads "nlohmann_json 3" "OpenCV COMPONENTS core imgproc imgcodecs"
                 "PCL COMPONENTS common search kdtree filters sample_consensus segmentation"
    IMPORTS hdf5)
endif()
