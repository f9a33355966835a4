# datagen throughput: prints JSON (frames/s per stage, scenes/s for the chain,
# peak memory). Run: build/default/bench/datagen/datagen_bench [scenes]
add_executable(datagen_bench datagen_bench.cc)
target_include_directories(datagen_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(datagen_bench PRIVATE actsee::datagen nlohmann_json::nlohmann_json)
actsee_set_warnings(datagen_bench)
