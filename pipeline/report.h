// The run's report (runs/NAME/report.md and report.html): one section per
// stage, whether it ran or was up to date and how long it took, its own
// summary (a stage may write summary.md into its output directory) and a
// link to every file it made, with the pictures shown inline.
#pragma once

#include <string>
#include <vector>

#include "pipeline/stage_runner.h"

namespace actsee::pipeline {

struct ReportInfo {
  std::string title;               // "actsee pipeline: runs/smoke (scale smoke)"
  std::vector<std::string> notes;  // lines printed under the title
};

// Markdown and HTML text for the stages' outputs under run_dir; links are
// relative to run_dir.
std::string ReportMarkdown(const std::string& run_dir, const ReportInfo& info,
                           const std::vector<StageReport>& stages);
std::string ReportHtml(const std::string& run_dir, const ReportInfo& info,
                       const std::vector<StageReport>& stages);

// Writes both, atomically. @throws InputError when they cannot be written.
void WriteReports(const std::string& run_dir, const ReportInfo& info,
                  const std::vector<StageReport>& stages);

}  // namespace actsee::pipeline
