# The documentation's own checks: no text file of the tree cites a document that a person who
# clones the repository does not have (cmake/CheckCitations.cmake), and that check finds what it
# must and nothing else (citations_check_test.cmake, on a tree of its own).
add_test(NAME citations_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckCitations.cmake)
add_test(NAME citations_check_finds
         COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/CheckCitations.cmake
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/citations
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/citations_check_test.cmake)
set_tests_properties(citations_check citations_check_finds PROPERTIES LABELS unit TIMEOUT 60)
