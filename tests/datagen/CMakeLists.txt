# datagen's suites; the default (unit) ones together stay well under a minute.
set(DG_LIBS actsee::datagen actsee::core_yaml)
actsee_add_test(datagen_dataset_test
  SOURCES dataset_test.cc dataset_values_test.cc dataset_merge_test.cc
  LIBS actsee::datagen actsee::hdf5 nlohmann_json::nlohmann_json)
actsee_add_test(datagen_renderer_test SOURCES renderer_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_scene_sampler_test SOURCES scene_sampler_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_sensor_model_test SOURCES sensor_model_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_segmentation_test SOURCES segmentation_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_features_test SOURCES features_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_generator_test SOURCES generator_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_world_json_test SOURCES world_json_test.cc LIBS actsee::datagen
  actsee::core_yaml nlohmann_json::nlohmann_json GTest::gmock)
actsee_add_test(datagen_config_test SOURCES config_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_cli_test SOURCES cli_test.cc LIBS ${DG_LIBS} LABELS integration)
add_dependencies(datagen_cli_test actsee)
actsee_add_test(datagen_sampler_coverage_test SOURCES sampler_coverage_test.cc LIBS ${DG_LIBS} LABELS slow)
actsee_add_test(datagen_two_tone_physics_test SOURCES two_tone_physics_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_case1_view_test SOURCES case1_view_test.cc LIBS ${DG_LIBS})
actsee_add_test(datagen_dataset_fuzz_test SOURCES dataset_fuzz_test.cc LIBS actsee::datagen LABELS slow)
