// The stage runner: provenance check, temporary output directory, rename.
#include "pipeline/stage_runner.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"
#include "pipeline/content_hash.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

// Removes leftovers "<name>.partial-*" and "<name>.old-*" of interrupted runs.
void RemoveLeftovers(const fs::path& final_dir) {
  std::error_code ec;
  const fs::path parent = final_dir.parent_path();
  if (!fs::is_directory(parent, ec)) return;
  const std::string partial = final_dir.filename().string() + ".partial-";
  const std::string old = final_dir.filename().string() + ".old-";
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(partial, 0) == 0 || name.rfind(old, 0) == 0) fs::remove_all(entry.path(), ec);
  }
}

std::map<std::string, std::string> HashOutputs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = fs::relative(entry.path(), dir).generic_string();
    if (rel == kProvenanceFile) continue;
    out[rel] = HashPath(entry.path().string());
  }
  return out;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

StageRunner::StageRunner(RunnerOptions options) : options_(std::move(options)) {}

std::string StageRunner::OutputDir(const Stage& stage) const {
  return (fs::path(options_.run_dir) / stage.output).string();
}

Provenance StageRunner::Wanted(const Stage& stage) const {
  Provenance p;
  p.stage = stage.name;
  p.tool_version = kVersion;
  p.settings = stage.settings;
  for (const auto& [label, path] : stage.inputs) {
    try {
      p.inputs[label] = HashPath(path);
    } catch (const InputError& e) {
      throw InputError("stage " + stage.name + ": input '" + label + "': " + e.what());
    }
  }
  return p;
}

std::string StageRunner::StaleReasonOf(const Stage& stage) const {
  if (options_.force) return "--force";
  return StaleReason(Wanted(stage), OutputDir(stage));
}

StageReport StageRunner::Run(const Stage& stage) {
  ACTSEE_DEMAND(static_cast<bool>(stage.run), "stage " + stage.name + " has no run function");
  StageReport report;
  report.name = stage.name;
  report.output_dir = OutputDir(stage);
  const fs::path final_dir(report.output_dir);
  Provenance wanted = Wanted(stage);
  report.reason = options_.force ? "--force" : StaleReason(wanted, report.output_dir);
  if (report.reason.empty()) {
    try {
      const std::string file = (final_dir / kProvenanceFile).string();
      report.recorded_seconds = ParseProvenance(ReadText(file), file).seconds;
    } catch (const InputError&) {
    }
    if (options_.log)
      *options_.log << fmt::format("[{}] up to date, skipped ({})\n", stage.name,
                                   report.output_dir);
    reports_.push_back(report);
    return report;
  }
  if (options_.log)
    *options_.log << fmt::format("[{}] running: {}\n", stage.name, report.reason) << std::flush;

  std::error_code ec;
  fs::create_directories(final_dir.parent_path(), ec);
  RemoveLeftovers(final_dir);
  const fs::path temp =
      final_dir.string() + ".partial-" + std::to_string(static_cast<long>(::getpid()));
  fs::remove_all(temp, ec);
  if (!fs::create_directories(temp, ec)) {
    throw InputError(temp.string() + ": cannot create output directory (" + ec.message() + ")");
  }
  StageContext context;
  context.out_dir = temp.string();
  const bool live = options_.terminal && options_.progress_out != nullptr;
  std::ostream* progress_out = options_.progress_out;
  const std::string name = stage.name;
  context.progress = [live, progress_out, name](double fraction, const std::string& what) {
    if (!live) return;
    *progress_out << fmt::format("\r\033[K[{}] {:3.0f}% {}", name, 100.0 * fraction, what)
                  << std::flush;
  };
  const auto started = std::chrono::steady_clock::now();
  try {
    stage.run(context);
  } catch (...) {
    if (live) *progress_out << "\r\033[K" << std::flush;
    fs::remove_all(temp, ec);
    throw;
  }
  if (live) *progress_out << "\r\033[K" << std::flush;
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  report.ran = true;
  wanted.outputs = HashOutputs(temp);
  wanted.seconds = report.seconds;
  WriteFileAtomically((temp / kProvenanceFile).string(), ProvenanceToJson(wanted));

  // Put the new outputs in place: the old directory steps aside first, so at
  // every moment either the old complete outputs or the new ones carry the
  // final name (or, between the two renames, none: the stage then re-runs).
  const fs::path old = final_dir.string() + ".old-" + std::to_string(static_cast<long>(::getpid()));
  if (fs::exists(final_dir, ec)) {
    fs::rename(final_dir, old, ec);
    if (ec)
      throw InputError(final_dir.string() + ": cannot replace the old output (" + ec.message() +
                       ")");
  }
  fs::rename(temp, final_dir, ec);
  if (ec)
    throw InputError(final_dir.string() + ": cannot put the output in place (" + ec.message() +
                     ")");
  fs::remove_all(old, ec);
  if (options_.log)
    *options_.log << fmt::format("[{}] done in {:.1f} s\n", stage.name, report.seconds)
                  << std::flush;
  reports_.push_back(report);
  return report;
}

}  // namespace actsee::pipeline
