# The installed package's heavy components from outside the tree:
# installs core, yaml, datagen, models, tables, planner and the actsee
# binary (with its configs) into a temporary prefix, builds examples/fit_table/ against it
# alone (find_package(actsee COMPONENTS tables) finding HDF5, PCL, OpenCV,
# libsvm and Ceres through the components' own files), makes a small dataset
# with the installed binary, and fits a table from it with the consumer.
#   cmake -DBUILD_DIR=<build> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -DGENERATOR=<gen> -P heavy_consumer.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
require_defined(heavy_consumer.cmake BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR)

set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})
install_components(${BUILD_DIR} ${prefix} core yaml datagen models tables planner tools data)
foreach(file actsee-datagen.cmake actsee-models.cmake actsee-tables.cmake)
  file(GLOB_RECURSE found ${prefix}/*/${file})
  if(NOT found)
    message(FATAL_ERROR "the prefix lacks the component file ${file}")
  endif()
endforeach()
# The reader's HDF5 internals stay private.
file(GLOB_RECURSE private ${prefix}/include/actsee/datagen/hdf5_file.h)
if(private)
  message(FATAL_ERROR "datagen's private header was installed: ${private}")
endif()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/fit_table -B ${consumer} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run(${CMAKE_COMMAND} --build ${consumer})

run(${prefix}/bin/actsee datagen --config ${prefix}/share/actsee/configs/datagen.yaml --scenes 6 --seed 5 --threads 1 --out ${WORK_DIR}/calib.h5)
run(${consumer}/fit_table ${WORK_DIR}/calib.h5 ${WORK_DIR}/fit.ptab)
message(STATUS "fit_table:\n${run_output}")
if(NOT run_output MATCHES "calib\\.h5: ([0-9]+) clusters, ([0-9]+) used" OR CMAKE_MATCH_1 EQUAL 0)
  message(FATAL_ERROR "fit_table read no clusters:\n${run_output}")
endif()
if(NOT run_output MATCHES "fit\\.ptab: 6 types, 720 rows")
  message(FATAL_ERROR "fit_table's table is not 6 types x 10 theta x their cells (16 for the two-tone boxes, 10 otherwise):\n${run_output}")
endif()
# The installed binary reads the consumer's table: the two agree on the format.
run(${prefix}/bin/actsee tables show ${WORK_DIR}/fit.ptab --json)
if(NOT run_output MATCHES "\"num_types\": 6")
  message(FATAL_ERROR "actsee tables show did not read the consumer's table:\n${run_output}")
endif()

# A dataset that is not one: the consumer gets datagen's InputError, exit 1.
file(WRITE ${WORK_DIR}/bad.h5 "not an HDF5 file")
execute_process(COMMAND ${consumer}/fit_table ${WORK_DIR}/bad.h5 ${WORK_DIR}/bad.ptab
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "bad\\.h5")
  message(FATAL_ERROR "a bad dataset gave exit ${rc}: ${err}")
endif()
# A consumer that enables C++ alone: datagen's HDF5 is not looked for (FindHDF5
# would stop on its C test without naming actsee), and the message says how
# to enable C.
expect_find_package_failure(${WORK_DIR}/no_c ${GENERATOR} ${prefix} "datagen"
                            "needs hdf5, which was not looked for: FindHDF5 compiles a C test.*LANGUAGES C CXX"
                            "CXX")
file(REMOVE_RECURSE ${WORK_DIR})
