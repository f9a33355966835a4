// `actsee pipeline`: the whole loop (generate, learn, fit, evaluate,
// benchmark) in one run directory, skipping what is up to date.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "pipeline/stages.h"

namespace actsee::apps {
namespace {

struct PipelineArgs {
  pipeline::PipelineOptions options;
};

void RunPipelineCommand(PipelineArgs& args) {
  args.options.log = &std::cout;
  args.options.terminal = ::isatty(2) != 0;
  args.options.progress_out = &std::cerr;
  const pipeline::PipelineResult r = pipeline::RunPipeline(args.options);
  int ran = 0;
  for (const auto& s : r.stages) ran += s.ran ? 1 : 0;
  std::cout << "pipeline done in " << static_cast<int>(r.seconds + 0.5) << " s (" << ran << " of "
            << r.stages.size() << " stages ran)\nreport: " << r.report_md << "\n        "
            << r.report_html << "\n";
}

}  // namespace

void AddPipelineCommands(CLI::App& app) {
  auto args = std::make_shared<PipelineArgs>();
  CLI::App* cmd = app.add_subcommand("pipeline",
                                     "run the whole loop: datagen -> train -> tables fit -> "
                                     "evaluate -> benchmark, then report.md/report.html; "
                                     "stages whose inputs and settings are unchanged are skipped");
  cmd->add_option("--out", args->options.out, "run directory (runs/NAME)")->required();
  cmd->add_option("--scale", args->options.scale,
                  "smoke, default or paper (configs/pipeline.yaml)");
  cmd->add_option("--config", args->options.config_path,
                  "scale presets (YAML; default: the built-in copy of configs/pipeline.yaml)");
  cmd->add_option("--scenarios", args->options.scenarios_dir,
                  "folder of the benchmark's scene files (default scenarios)");
  cmd->add_option("--threads", args->options.threads,
                  "worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--force", args->options.force, "run every stage, even those up to date");
  cmd->callback([cmd, args] {
    CheckOutputsApart(*cmd, {"--out"});
    RunPipelineCommand(*args);
  });
}

}  // namespace actsee::apps
