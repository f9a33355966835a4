actsee_add_test(table_reader_test SOURCES table_reader_test.cc observation_table_test.cc LIBS actsee::planner)
# Tests of the embedded planner (planner/), mirroring its files.
actsee_add_test(planner_despot_test SOURCES despot_test.cc LIBS actsee::planner)
actsee_add_test(planner_hungarian_test SOURCES hungarian_test.cc LIBS actsee::planner)
actsee_add_test(planner_object_search_test SOURCES object_search_test.cc LIBS actsee::planner)
actsee_add_test(planner_model_memo_test SOURCES model_memo_test.cc LIBS actsee::planner)
actsee_add_test(planner_belief_test SOURCES belief_test.cc LIBS actsee::planner)
actsee_add_test(planner_scenarios_test SOURCES scenarios_test.cc LIBS actsee::planner actsee::core_yaml)
actsee_add_test(planner_policies_test SOURCES policies_test.cc LIBS actsee::planner actsee::core_yaml)
actsee_add_test(planner_clairvoyant_test SOURCES clairvoyant_test.cc LIBS actsee::planner actsee::core_yaml)
actsee_add_test(planner_plan_command_test SOURCES plan_command_test.cc LABELS integration)
add_dependencies(planner_plan_command_test actsee)
actsee_add_test(planner_rock_sample_test SOURCES rock_sample_test.cc LIBS actsee::planner)
# planner_bench with tiny arguments (a few seconds): only where benchmarks
# are built (the asan preset builds none).
if(ACTSEE_BUILD_BENCHMARKS)
  actsee_add_test(planner_bench_smoke_test SOURCES planner_bench_test.cc
    LIBS nlohmann_json::nlohmann_json LABELS integration)
  target_compile_definitions(planner_bench_smoke_test PRIVATE ACTSEE_PLANNER_BENCH="$<TARGET_FILE:planner_bench>")
  add_dependencies(planner_bench_smoke_test planner_bench)
endif()
actsee_add_test(planner_registry_test SOURCES registry_test.cc LIBS actsee::planner)
