# datagen throughput: prints JSON (frames/s per stage, scenes/s for the chain,
# peak memory). Run: build/default/bench/datagen/datagen_bench [scenes]
add_executable(datagen_bench datagen_bench.cc)
target_include_directories(datagen_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(datagen_bench PRIVATE actsee::datagen nlohmann_json::nlohmann_json)
actsee_set_warnings(datagen_bench)

# What the camera shows of the two-tone objects' non-blue halves, by
# occlusion level and orientation (docs/decisions-datagen.md, the camera).
# Run: build/default/bench/datagen/two_tone_probe [scenes] [seed] [camera.yaml]
add_executable(two_tone_probe two_tone_probe.cc)
target_include_directories(two_tone_probe PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(two_tone_probe PRIVATE actsee::datagen actsee::core_yaml nlohmann_json::nlohmann_json)
actsee_set_warnings(two_tone_probe)

# Objects per observation cell from the scene sampler alone (no rendering):
# sizing the calibration set and tuning the sampler's aims (docs/pipeline.md).
# Run: build/default/bench/datagen/sampler_cells [scenes] [seed] [min]
add_executable(sampler_cells sampler_cells.cc)
target_include_directories(sampler_cells PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sampler_cells PRIVATE actsee::datagen nlohmann_json::nlohmann_json)
actsee_set_warnings(sampler_cells)

# How correlated repeated looks at one view are: the look concentration a by
# the calibration set's across-view spread against the within-view pairs of
# fresh renders of each scene (docs/tables.md, "Look concentration").
# Run: build/default/bench/datagen/look_repeat_probe --models DIR [--scenes N] [--looks L]
add_executable(look_repeat_probe look_repeat_probe.cc)
target_include_directories(look_repeat_probe PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(look_repeat_probe PRIVATE actsee::tables actsee::datagen actsee::models)
actsee_set_warnings(look_repeat_probe)
