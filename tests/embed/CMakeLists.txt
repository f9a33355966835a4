# The installed package consumed from outside the tree: examples/embed/ (the
# planner alone: install, configure, build, check the link line, run one
# seeded episode; unknown and absent components refused), examples/fit_table/
# (the heavy components: read a dataset, fit a table).
if(ACTSEE_INSTALL)
  add_test(NAME embed_install_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DGENERATOR=${CMAKE_GENERATOR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
  set_tests_properties(embed_install_consumer PROPERTIES LABELS integration TIMEOUT 300)
  add_test(NAME embed_heavy_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/heavy_consumer -DGENERATOR=${CMAKE_GENERATOR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/heavy_consumer.cmake)
  set_tests_properties(embed_heavy_consumer PROPERTIES LABELS integration TIMEOUT 300)
endif()

# A shared-library build of the planner and core, from scratch: a second
# configure of the whole tree, so it is `slow` (outside the default run).
add_test(NAME embed_shared_build
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/shared_build
                 -DGENERATOR=${CMAKE_GENERATOR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/shared_build.cmake)
set_tests_properties(embed_shared_build PROPERTIES LABELS "slow;integration" TIMEOUT 1200)
