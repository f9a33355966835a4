# actsee::pipeline: the stage runner (provenance, atomic output directories,
# scale presets, report); the presets hold the tables fit's confusable
# options, hence actsee::tables. report.html renders the stages' summaries
# with cmark-gfm (PRIVATE: no header shows it). actsee::pipeline_stages: the
# real stages of `actsee pipeline`, on top of every other stage's library.
actsee_add_library(pipeline SOURCES
  content_hash.cc
  pipeline_config.cc
  provenance.cc
  report.cc
  stage_runner.cc
  PUBLIC actsee::core actsee::tables
  PRIVATE actsee::core_yaml actsee::planner nlohmann_json::nlohmann_json fmt::fmt
          actsee::cmark_gfm)

actsee_add_library(pipeline_stages SOURCES
  benchmark.cc
  perception_runs.cc
  plan_json.cc
  stages.cc
  PUBLIC actsee::pipeline actsee::perception actsee::evaluate
  PRIVATE actsee::datagen actsee::models actsee::train actsee::tables actsee::evaluate actsee::planner
          actsee::core_yaml nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

if(ACTSEE_INSTALL)
  actsee_install_component(pipeline TARGETS actsee_pipeline actsee_pipeline_stages HEADER_DIRS pipeline
    REQUIRES core yaml perception evaluate datagen models train tables planner
    DEPENDENCIES Threads "nlohmann_json 3" fmt IMPORTS cmark_gfm)
endif()
