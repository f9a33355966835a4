# core's per-scene geometry (region occlusion through the camera).
# Run: build/default/bench/core/core_bench
add_executable(core_bench region_occlusion_bench.cc)
target_include_directories(core_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(core_bench PRIVATE actsee::core benchmark::benchmark)
actsee_set_warnings(core_bench)
