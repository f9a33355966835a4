# Tests of the pipeline (pipeline/), mirroring its files.
actsee_add_test(pipeline_stage_runner_test SOURCES stage_runner_test.cc LIBS actsee::pipeline)
actsee_add_test(pipeline_config_test SOURCES pipeline_config_test.cc LIBS actsee::pipeline)
actsee_add_test(pipeline_report_test SOURCES report_test.cc LIBS actsee::pipeline)
actsee_add_test(pipeline_plan_json_test SOURCES plan_json_test.cc
  LIBS actsee::pipeline_stages actsee::planner nlohmann_json::nlohmann_json)
# `actsee pipeline --scale smoke` end to end (a few minutes on two cores: see
# docs/pipeline.md for the measured time and the label it carries).
actsee_add_test(pipeline_smoke_test SOURCES pipeline_smoke_test.cc
  LIBS actsee::planner nlohmann_json::nlohmann_json GTest::gmock LABELS integration)
add_dependencies(pipeline_smoke_test actsee)
# Case 1 with perception in the loop on a small seeded pipeline: DESPOT
# declares "none" in no run (about a minute and a half on two cores).
actsee_add_test(case1_perception_test SOURCES case1_perception_test.cc
  LIBS nlohmann_json::nlohmann_json LABELS slow)
add_dependencies(case1_perception_test actsee)
actsee_add_test(pipeline_perception_setup_test SOURCES perception_setup_test.cc
  LIBS actsee::pipeline_stages actsee::planner GTest::gmock)
actsee_add_test(pipeline_benchmark_options_test SOURCES benchmark_options_test.cc
  LIBS actsee::pipeline_stages actsee::planner nlohmann_json::nlohmann_json)
