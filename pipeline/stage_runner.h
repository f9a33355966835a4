// Runs the pipeline's stages one after another in a run directory. A stage
// writes its outputs into a temporary directory; once it returns, its
// provenance record is written there and the directory is renamed into
// place, so an interrupted run leaves no output that looks complete and the
// next run resumes at the first stage that did not finish. A stage whose
// outputs exist with a matching provenance record is skipped.
#pragma once

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/provenance.h"

namespace actsee::pipeline {

struct StageContext {
  std::string out_dir;  // the temporary directory the stage writes into
  // fraction in [0, 1] of the stage done; shown on a terminal only.
  std::function<void(double fraction, const std::string& what)> progress;
};

struct Stage {
  std::string name;    // "train-svm"
  std::string output;  // output directory, relative to the run directory ("models")
  // Label -> path of each input (a file or a directory; relative paths are
  // taken from the current directory). Their content hashes go into the
  // provenance, so a changed input makes the stage stale.
  std::map<std::string, std::string> inputs;
  std::map<std::string, std::string> settings;
  std::function<void(const StageContext&)> run;
};

struct StageReport {
  std::string name;
  std::string output_dir;         // final output directory
  bool ran = false;               // false: skipped, up to date
  std::string reason;             // why it ran (empty when skipped)
  double seconds = 0.0;           // this run's time (0 when skipped)
  double recorded_seconds = 0.0;  // time of the run that made the outputs
};

struct RunnerOptions {
  std::string run_dir;
  bool force = false;           // run every stage, whatever its provenance
  std::ostream* log = nullptr;  // one line per stage (null: silent)
  bool terminal = false;        // live progress on `progress_out`
  std::ostream* progress_out = nullptr;
};

class StageRunner {
 public:
  explicit StageRunner(RunnerOptions options);

  // Path of a stage's final output directory.
  std::string OutputDir(const Stage& stage) const;
  // Why the stage would run now (empty: up to date). @throws InputError
  // when an input is missing.
  std::string StaleReasonOf(const Stage& stage) const;
  // Skips or runs the stage. The stage's own exceptions pass through, after
  // its temporary directory is removed. @throws InputError when an input is
  // missing or the output cannot be put in place.
  StageReport Run(const Stage& stage);

  const std::vector<StageReport>& reports() const { return reports_; }

 private:
  Provenance Wanted(const Stage& stage) const;
  RunnerOptions options_;
  std::vector<StageReport> reports_;
};

}  // namespace actsee::pipeline
