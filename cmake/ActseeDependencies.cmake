# Every third-party dependency of actsee, found once here so that the stages
# only link what they need. All come from Debian packages (scripts/install-deps).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# OpenCV: only the modules actsee uses.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)

# PCL: components only; ${PCL_LIBRARIES} would drag in VTK (DESIGN.md section 11).
find_package(PCL REQUIRED COMPONENTS common search kdtree filters sample_consensus segmentation)

# Ceres 2.1 (glog is silenced where it is used).
find_package(Ceres REQUIRED)

# HDF5: the serial C and C++ libraries (libpcl-dev also pulls in the MPI flavour).
set(HDF5_PREFER_PARALLEL FALSE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
if(NOT TARGET actsee_hdf5)
  add_library(actsee_hdf5 INTERFACE)
  target_include_directories(actsee_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(actsee_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_C_LIBRARIES})
  target_compile_definitions(actsee_hdf5 INTERFACE ${HDF5_DEFINITIONS})
  add_library(actsee::hdf5 ALIAS actsee_hdf5)
endif()

# libsvm ships no CMake config: find the library and <libsvm/svm.h>.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY NAMES svm REQUIRED)
if(NOT TARGET actsee_libsvm)
  add_library(actsee_libsvm INTERFACE)
  target_include_directories(actsee_libsvm SYSTEM INTERFACE ${LIBSVM_INCLUDE_DIR})
  target_link_libraries(actsee_libsvm INTERFACE ${LIBSVM_LIBRARY})
  add_library(actsee::libsvm ALIAS actsee_libsvm)
endif()

if(ACTSEE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ACTSEE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
