// The `actsee` command line: one binary, one subcommand per job. Exit codes:
// 0 success, 1 a job that failed on its input (actsee::InputError), 2 a usage
// error, 3 an internal error (any other exception: a bug or a failure of the
// machine, never reported as bad input).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "apps/commands.h"
#include "core/error.h"
#include "core/version.h"

namespace {

constexpr int kExitInputError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "actsee: learn the perception model of a robot that searches a cluttered shelf, "
      "and plan with it (act to see, see to act)."};
  app.name("actsee");
  app.set_version_flag("--version", std::string("actsee ") + actsee::kVersion);
  app.require_subcommand(1);
  actsee::apps::AddSceneCommands(app);
  actsee::apps::AddTablesCommands(app);
  actsee::apps::AddDatagenCommands(app);
  actsee::apps::AddTrainCommands(app);
  actsee::apps::AddPlanCommands(app);
  actsee::apps::AddPipelineCommands(app);
  actsee::apps::AddEvaluateCommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "actsee: " << OneLine(e.what()) << " (see actsee --help)\n";
    return kExitUsage;
  } catch (const actsee::InputError& e) {
    std::cerr << "actsee: " << OneLine(e.what()) << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "actsee: internal error: " << OneLine(e.what()) << "\n";
    return kExitInternal;
  }
  return 0;
}
