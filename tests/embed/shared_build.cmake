# actsee built as shared libraries (-DBUILD_SHARED_LIBS=ON):
# configures the source tree into a scratch folder, builds the planner and
# core as shared libraries, installs them into a temporary prefix, builds
# examples/embed/ against it and runs one seeded episode; checks that the
# consumer needs libactsee_planner.so and libactsee_core.so (no archive) and
# that the installed planner finds core through its $ORIGIN run path.
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -DGENERATOR=<gen> -DBUILD_TYPE=<type> -P shared_build.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
require_defined(shared_build.cmake SOURCE_DIR WORK_DIR GENERATOR BUILD_TYPE)

set(build ${WORK_DIR}/build)
set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DBUILD_SHARED_LIBS=ON -DACTSEE_BUILD_TESTS=OFF -DACTSEE_BUILD_BENCHMARKS=OFF -DACTSEE_BUILD_PYTHON=OFF)
run(${CMAKE_COMMAND} --build ${build} --target actsee_planner actsee_core)
install_components(${build} ${prefix} core planner)
file(GLOB planner_so ${prefix}/lib*/libactsee_planner.so)
if(NOT planner_so)
  message(FATAL_ERROR "no libactsee_planner.so under ${prefix}")
endif()
file(GLOB archives ${prefix}/lib*/libactsee_*.a)
if(archives)
  message(FATAL_ERROR "a shared build installed archives: ${archives}")
endif()

find_program(READELF readelf REQUIRED)
run(${READELF} -d ${planner_so})
if(NOT run_output MATCHES "NEEDED[^\n]*libactsee_core\\.so\\.0\\.2" OR NOT run_output MATCHES "(RUNPATH|RPATH)[^\n]*\\$ORIGIN")
  message(FATAL_ERROR "the installed planner does not find core beside it:\n${run_output}")
endif()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embed -B ${consumer} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run(${CMAKE_COMMAND} --build ${consumer})
run(${READELF} -d ${consumer}/robot_loop)
if(NOT run_output MATCHES "NEEDED[^\n]*libactsee_planner\\.so\\.0\\.2")
  message(FATAL_ERROR "robot_loop does not load libactsee_planner.so:\n${run_output}")
endif()

run(${consumer}/robot_loop --seed 3 --trials 50)
message(STATUS "robot_loop (shared):\n${run_output}")
if(NOT run_output MATCHES "DECLARE_FIND\\(0\\) reward 10")
  message(FATAL_ERROR "the episode did not end by finding object 0:\n${run_output}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
