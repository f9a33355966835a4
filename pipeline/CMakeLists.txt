# actsee::pipeline: the stage runner (provenance, atomic output directories,
# scale presets, report). actsee::pipeline_stages: the real stages of
# `actsee pipeline`, on top of every other stage's library.
actsee_add_library(pipeline SOURCES
  content_hash.cc
  pipeline_config.cc
  provenance.cc
  report.cc
  stage_runner.cc
  PUBLIC actsee::core
  PRIVATE actsee::core_yaml nlohmann_json::nlohmann_json fmt::fmt)

actsee_add_library(pipeline_stages SOURCES
  benchmark.cc
  stages.cc
  PUBLIC actsee::pipeline actsee::perception actsee::evaluate
  PRIVATE actsee::datagen actsee::models actsee::train actsee::tables actsee::evaluate actsee::planner
          actsee::core_yaml nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
