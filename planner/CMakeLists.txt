# actsee::planner: the embedded planner. C++17, the standard library and
# actsee::core only, so a robot's process can embed it (docs/design.md section 2).
add_library(actsee_planner
  belief.cc
  clairvoyant.cc
  despot.cc
  episode.cc
  episode_stats.cc
  observation_source.cc
  hungarian.cc
  object_search.cc
  object_search_moves.cc
  object_search_step.cc
  object_search_bounds.cc
  observation_table.cc
  plan_runs.cc
  robot_planner.cc
  table_reader.cc
  policies.cc
  registry.cc
  rock_sample.cc
  synthetic_table.cc
)
add_library(actsee::planner ALIAS actsee_planner)
target_link_libraries(actsee_planner PUBLIC actsee::core)
actsee_set_warnings(actsee_planner)

# The installed package's planner component: std + core only (cmake/ActseeInstall.cmake).
set_target_properties(actsee_planner PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(ACTSEE_INSTALL)
  actsee_install_component(planner TARGETS actsee_planner HEADER_DIRS planner REQUIRES core)
endif()
