actsee_add_test(table_format_test SOURCES table_format_test.cc LIBS actsee::tables actsee::planner)
actsee_add_test(soft_counts_test SOURCES soft_counts_test.cc LIBS actsee::tables)
actsee_add_test(concentration_test SOURCES concentration_test.cc LIBS actsee::tables actsee::planner)
actsee_add_test(confusable_test SOURCES confusable_test.cc LIBS actsee::tables actsee::planner)
actsee_add_test(table_fit_test SOURCES table_fit_test.cc LIBS actsee::tables
  nlohmann_json::nlohmann_json)
actsee_add_test(synthetic_table_test SOURCES synthetic_table_test.cc LIBS actsee::tables actsee::planner)
actsee_add_test(table_compare_test SOURCES table_compare_test.cc LIBS actsee::tables)
actsee_add_test(tables_commands_test SOURCES tables_commands_test.cc LIBS actsee::tables actsee::planner
  nlohmann_json::nlohmann_json
  LABELS integration)
actsee_add_test(tables_fit_command_test SOURCES tables_fit_command_test.cc
  LIBS actsee::tables actsee::planner actsee::datagen actsee::models actsee::hdf5
  nlohmann_json::nlohmann_json LABELS integration)
# Renders a small calibration set with `actsee datagen` and re-renders it.
actsee_add_test(look_pairs_fit_test SOURCES look_pairs_fit_test.cc
  LIBS actsee::tables actsee::planner actsee::datagen actsee::models nlohmann_json::nlohmann_json
  LABELS integration)
# The command tests run the actsee binary.
add_dependencies(tables_commands_test actsee)
add_dependencies(tables_fit_command_test actsee)
add_dependencies(look_pairs_fit_test actsee)
# bench/tables/bearing_probe on a tiny dataset and SVM: only where benchmarks
# are built (the asan preset builds none).
if(ACTSEE_BUILD_BENCHMARKS)
  actsee_add_test(bearing_probe_test SOURCES bearing_probe_test.cc
    LIBS actsee::datagen actsee::models nlohmann_json::nlohmann_json LABELS integration)
  target_compile_definitions(bearing_probe_test PRIVATE
    ACTSEE_BEARING_PROBE="$<TARGET_FILE:bearing_probe>")
  add_dependencies(bearing_probe_test bearing_probe)
endif()
# The blue-only views read alike through the whole chain (a minute of CPU).
actsee_add_test(blue_only_ratio_test SOURCES blue_only_ratio_test.cc
  LIBS actsee::datagen actsee::models LABELS slow)
