# Tests of the embedded planner (planner/), mirroring its files.
actsee_add_test(planner_despot_test SOURCES despot_test.cc LIBS actsee::planner)
actsee_add_test(planner_hungarian_test SOURCES hungarian_test.cc LIBS actsee::planner)
actsee_add_test(planner_object_search_test SOURCES object_search_test.cc LIBS actsee::planner)
actsee_add_test(planner_belief_test SOURCES belief_test.cc LIBS actsee::planner)
actsee_add_test(planner_scenarios_test SOURCES scenarios_test.cc LIBS actsee::planner actsee::core_yaml)
actsee_add_test(planner_plan_command_test SOURCES plan_command_test.cc LABELS integration)
add_dependencies(planner_plan_command_test actsee)
actsee_add_test(planner_rock_sample_test SOURCES rock_sample_test.cc LIBS actsee::planner)
