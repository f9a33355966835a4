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

# PCL: components only; ${PCL_LIBRARIES} would drag in VTK (docs/design.md section 11).
find_package(PCL REQUIRED COMPONENTS common search kdtree filters sample_consensus segmentation)

# Ceres 2.1 (glog is silenced where it is used).
find_package(Ceres REQUIRED)

# HDF5 (the serial C library), libsvm and cmark-gfm (report.html's Markdown,
# pipeline/ only) ship no CMake targets: actsee::hdf5, actsee::libsvm,
# actsee::libsvm_static and actsee::cmark_gfm are made in
# ActseeImportedTargets.cmake, which the installed package uses too.
include(ActseeImportedTargets)
actsee_import_hdf5(REQUIRED)
actsee_import_libsvm(REQUIRED)
actsee_import_cmark_gfm(REQUIRED)

if(ACTSEE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ACTSEE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
