add_executable(tables_bench tables_bench.cc)
target_include_directories(tables_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tables_bench PRIVATE actsee::tables actsee::planner benchmark::benchmark)
actsee_set_warnings(tables_bench)

# The table reader's libFuzzer target is in bench/fuzz (the fuzz preset).
