actsee_add_test(core_test
  SOURCES occlusion_test.cc region_occlusion_test.cc collision_test.cc camera_test.cc catalog_test.cc random_scene_test.cc
    progress_test.cc fnv1a_test.cc atomic_file_test.cc output_paths_test.cc splitmix64_test.cc parallel_for_test.cc shard_test.cc
    look_tail_test.cc rewards_test.cc
  LIBS actsee::core GTest::gmock)
actsee_add_test(core_yaml_test
  SOURCES yaml/world_files_test.cc yaml/yaml_fields_test.cc yaml/rewards_file_test.cc
  LIBS actsee::core_yaml GTest::gmock)

# core/ and planner/ must build with the standard library and Eigen alone
# (plus core/ for the planner), so that the planner can be embedded:
# (1) a configure-time check of what their targets link,
foreach(check "actsee_core=Eigen3::Eigen" "actsee_planner=actsee::core")
  string(REPLACE "=" ";" pair "${check}")
  list(GET pair 0 target)
  list(GET pair 1 allowed)
  if(TARGET ${target})
    get_target_property(linked ${target} LINK_LIBRARIES)
    foreach(lib IN LISTS linked)
      if(NOT lib STREQUAL allowed)
        message(FATAL_ERROR "${target} links ${lib}: it may link only ${allowed}")
      endif()
    endforeach()
  endif()
endforeach()
# (2) a test that every #include in them is the standard library, Eigen, or
# their own headers.
add_test(NAME core_and_planner_include_only_std_and_eigen
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(core_and_planner_include_only_std_and_eigen PROPERTIES LABELS unit)
# (3) adding a shape: every enumerator has its traits row and every file that
# names a shape is on docs/extending.md's list.
add_test(NAME shape_sites_are_listed
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/shape_sites.cmake)
set_tests_properties(shape_sites_are_listed PROPERTIES LABELS unit)
actsee_add_test(core_yaml_scene_fuzz_test SOURCES yaml/scene_fuzz_test.cc LIBS actsee::core_yaml LABELS slow)
