add_executable(tables_bench tables_bench.cc)
target_include_directories(tables_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tables_bench PRIVATE actsee::tables actsee::planner benchmark::benchmark)
actsee_set_warnings(tables_bench)

# The table reader's libFuzzer target is in bench/fuzz (the fuzz preset).

# Where the box stands: the two-tone boxes' confusion by lateral band of the
# shelf, per theta level, on a calibration set (docs/tables.md, "Where the box
# stands: a probe"). Run:
#   build/default/bench/tables/bearing_probe --data CALIB.h5 --models DIR [--bands 2,13]
add_executable(bearing_probe bearing_probe.cc)
target_include_directories(bearing_probe PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bearing_probe PRIVATE actsee::tables actsee::datagen actsee::models
                      nlohmann_json::nlohmann_json)
actsee_set_warnings(bearing_probe)
