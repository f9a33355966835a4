// Each stage's subcommands register themselves on the `actsee` app here;
// a subcommand's callback throws InputError for bad input (exit 1).
#pragma once

#include <CLI/CLI.hpp>

namespace actsee::apps {

void AddSceneCommands(CLI::App& app);
void AddTablesCommands(CLI::App& app);
void AddDatagenCommands(CLI::App& app);
void AddTrainCommands(CLI::App& app);
void AddPlanCommands(CLI::App& app);
void AddPipelineCommands(CLI::App& app);
void AddEvaluateCommands(CLI::App& app);

}  // namespace actsee::apps
