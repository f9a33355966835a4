# Tests of the embedded planner (planner/), mirroring its files.
actsee_add_test(planner_despot_test SOURCES despot_test.cc LIBS actsee::planner)
