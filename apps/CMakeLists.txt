# The `actsee` command line (CLI11): one binary, subcommands per stage.
add_executable(actsee main.cc world_options.cc scene_commands.cc datagen_commands.cc tables_commands.cc
  plan_commands.cc perception_plan.cc pipeline_commands.cc train_commands.cc evaluate_commands.cc)
target_include_directories(actsee PRIVATE ${PROJECT_SOURCE_DIR})
# libsvm first: libpcl_ml (pulled in by PCL's segmentation) exports its own
# svm_train/svm_predict* with another struct layout; whichever library comes
# first on the link line wins, and PCL's crashes ColourSvm (docs/decisions-pipeline.md).
target_link_libraries(actsee PRIVATE
  actsee::libsvm actsee::core actsee::core_yaml actsee::evaluate actsee::datagen actsee::tables actsee::planner
  actsee::models actsee::train actsee::perception actsee::pipeline_stages
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
actsee_set_warnings(actsee)
