add_executable(bench_models models_benchmark.cc)
target_include_directories(bench_models PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_models PRIVATE actsee::train actsee::models actsee::datagen benchmark::benchmark)
actsee_set_warnings(bench_models)
