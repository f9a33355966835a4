actsee_add_test(cli_test SOURCES cli_test.cc LIBS nlohmann_json::nlohmann_json GTest::gmock
  LABELS integration)
add_dependencies(cli_test actsee)
actsee_add_test(scene_random_test SOURCES scene_random_test.cc LIBS actsee::core_yaml actsee::evaluate
  LABELS integration)
add_dependencies(scene_random_test actsee)
actsee_add_test(hardening_cli_test SOURCES hardening_cli_test.cc
  LIBS actsee::datagen nlohmann_json::nlohmann_json GTest::gmock LABELS integration)
add_dependencies(hardening_cli_test actsee)
