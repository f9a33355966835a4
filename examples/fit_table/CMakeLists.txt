# An out-of-tree consumer of the installed actsee package's heavy components
# (docs/embedding.md): it links actsee::tables (and the planner, to read the
# table back), which brings datagen (HDF5,
# PCL, OpenCV), models (libsvm) and Ceres through their component files.
#   cmake -S examples/fit_table -B build-fit -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-fit
cmake_minimum_required(VERSION 3.22)
project(actsee_fit_table_example LANGUAGES C CXX)

find_package(actsee 0.2 CONFIG REQUIRED COMPONENTS tables planner)

add_executable(fit_table fit_table.cc)
target_compile_features(fit_table PRIVATE cxx_std_17)
target_link_libraries(fit_table PRIVATE actsee::tables actsee::planner)
