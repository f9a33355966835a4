# The `actsee` command line (CLI11): one binary, subcommands per stage.
add_executable(actsee main.cc cli_checks.cc world_options.cc scene_commands.cc datagen_commands.cc
  train_commands.cc tables_commands.cc plan_commands.cc perception_plan.cc
  evaluate_commands.cc pipeline_commands.cc)
target_include_directories(actsee PRIVATE ${PROJECT_SOURCE_DIR})
# libsvm 3.24 reaches the binary through actsee::models, which links the
# static archive whole: libpcl_ml (pulled in by PCL's segmentation) exports
# an older libsvm under the same names (docs/decisions-models.md).
target_link_libraries(actsee PRIVATE
  actsee::core actsee::core_yaml actsee::evaluate actsee::datagen actsee::models actsee::train
  actsee::tables actsee::planner actsee::perception actsee::pipeline_stages
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
actsee_set_warnings(actsee)
if(ACTSEE_INSTALL)
  install(TARGETS actsee RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
endif()
