add_executable(tables_bench tables_bench.cc)
target_include_directories(tables_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tables_bench PRIVATE actsee::tables actsee::planner benchmark::benchmark)
actsee_set_warnings(tables_bench)

# libFuzzer target of the planner's table reader, when the compiler is clang
# (bench/tables/fuzz_table_reader.sh builds and runs it with any compiler
# setup, as long as clang++ is installed).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(table_reader_fuzzer table_reader_fuzzer.cc)
  target_include_directories(table_reader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(table_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(table_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(table_reader_fuzzer PRIVATE actsee::planner)
endif()
