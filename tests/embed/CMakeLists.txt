# The installed package consumed from outside the tree (examples/embed/):
# install, configure, build, check the link line, run one seeded episode.
if(ACTSEE_INSTALL)
  add_test(NAME embed_install_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DGENERATOR=${CMAKE_GENERATOR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
  set_tests_properties(embed_install_consumer PROPERTIES LABELS integration TIMEOUT 300)
endif()
