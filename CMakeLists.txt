# actsee: learn the perception model of a shelf-searching robot, and plan with it.
# One library target per folder (docs/design.md section 2); heavy dependencies stay
# PRIVATE to the folder that needs them.
cmake_minimum_required(VERSION 3.22)
project(actsee VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ACTSEE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ACTSEE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ACTSEE_WERROR "Treat warnings as errors" OFF)
option(ACTSEE_BUILD_PYTHON "Build the Python module (when pybind11 and Python 3 are found)" ON)
option(ACTSEE_INSTALL "Install rules and the CMake package (docs/embedding.md)" ON)
option(BUILD_SHARED_LIBS "Build actsee's libraries shared instead of static (docs/embedding.md)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ActseeWarnings)
include(ActseeLibrary)
include(ActseeDependencies)
include(ActseeInstall)

add_subdirectory(core)
# Folders below are added as they get real code (never as empty stubs).
foreach(stage datagen models train tables planner evaluate perception pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
add_subdirectory(apps)
if(ACTSEE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ACTSEE_INSTALL)
  install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/actsee/configs COMPONENT data)
  install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/actsee/scenarios COMPONENT data)
  actsee_write_package()
endif()

if(ACTSEE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ACTSEE_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
