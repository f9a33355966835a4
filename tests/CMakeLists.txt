# GoogleTest suites mirroring the source folders; ctest labels: unit,
# integration, slow (slow is outside the default run).
include(GoogleTest)

# actsee_add_test(<name> SOURCES ... LIBS ... [LABELS ...])
function(actsee_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ACTSEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ACTSEE_BINARY="$<TARGET_FILE:actsee>")
  actsee_set_warnings(${name})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(stage core apps datagen models train tables planner evaluate perception pipeline embed python scripts docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
