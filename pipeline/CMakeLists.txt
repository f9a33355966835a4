# actsee::pipeline: the stage runner (provenance, atomic output directories,
# scale presets, report). actsee::pipeline_stages: the real stages of
# `actsee pipeline`, on top of every other stage's library.
add_library(actsee_pipeline
  content_hash.cc
  pipeline_config.cc
  provenance.cc
  report.cc
  stage_runner.cc)
add_library(actsee::pipeline ALIAS actsee_pipeline)
target_link_libraries(actsee_pipeline
  PUBLIC actsee::core
  PRIVATE actsee::core_yaml nlohmann_json::nlohmann_json fmt::fmt)
actsee_set_warnings(actsee_pipeline)

add_library(actsee_pipeline_stages
  benchmark.cc
  stages.cc)
add_library(actsee::pipeline_stages ALIAS actsee_pipeline_stages)
target_link_libraries(actsee_pipeline_stages
  PUBLIC actsee::pipeline actsee::perception
  PRIVATE actsee::datagen actsee::models actsee::train actsee::tables actsee::evaluate actsee::planner
          actsee::core_yaml nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
actsee_set_warnings(actsee_pipeline_stages)
