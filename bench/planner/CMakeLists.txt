# planner_bench: DESPOT's value and timing against its per-step budget on
# RockSample and on the paper's object-search cases; prints one JSON object.
add_executable(planner_bench planner_bench.cc)
target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(planner_bench PRIVATE actsee::planner actsee::core_yaml CLI11::CLI11)
actsee_set_warnings(planner_bench)
