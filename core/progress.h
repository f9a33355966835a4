// One progress line for every job that takes more than a few seconds
// (benchmark, datagen, the SVM grid search, tables fit with
// cross-validation, the pipeline's stages), not one per command: "label:
// 120/800 episodes, about 2 min 10 s left", redrawn in place on a terminal
// (at most every 0.2 s), nothing at all in a pipe or a log.
#pragma once

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace actsee::core {

// "4 s", "2 min 10 s", "1 h 05 min".
std::string DurationText(double seconds);

// "done/total unit, about T left" (the time left from the rate so far;
// none before the first unit is done, or without a total when total <= 0:
// "done unit").
std::string ProgressText(long long done, long long total, const std::string& unit,
                         double elapsed_seconds);

class ProgressLine {
 public:
  // `out` null or `terminal` false: silent. The caller decides whether
  // `out` is a terminal (library code does not look at file descriptors).
  ProgressLine(std::string label, std::string unit, std::ostream* out, bool terminal);
  ~ProgressLine() { Finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Thread-safe. `detail` is printed after the label ("coarse grid").
  void Update(long long done, long long total, const std::string& detail = "");
  // Clears the live line. Idempotent.
  void Finish();
  double elapsed_seconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_, unit_;
  std::ostream* out_;
  Clock::time_point started_ = Clock::now(), last_drawn_{};
  bool drawn_ = false;
  std::mutex mutex_;
};

}  // namespace actsee::core
