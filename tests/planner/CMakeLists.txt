# Tests of the embedded planner (planner/), mirroring its files.
actsee_add_test(planner_despot_test SOURCES despot_test.cc LIBS actsee::planner)
actsee_add_test(planner_hungarian_test SOURCES hungarian_test.cc LIBS actsee::planner)
actsee_add_test(planner_object_search_test SOURCES object_search_test.cc LIBS actsee::planner)
actsee_add_test(planner_belief_test SOURCES belief_test.cc LIBS actsee::planner)
actsee_add_test(table_reader_test SOURCES table_reader_test.cc LIBS actsee::planner)
