// The progress line: rate-limited redraws in place, ETA from the rate so far.
#include "core/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace actsee::core {

std::string DurationText(double seconds) {
  char text[48];
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) {
    std::snprintf(text, sizeof text, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%ld min %ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

std::string ProgressText(long long done, long long total, const std::string& unit,
                         double elapsed_seconds) {
  if (total <= 0) return std::to_string(done) + " " + unit;
  std::string text = std::to_string(done) + "/" + std::to_string(total) + " " + unit;
  if (done > 0 && done < total) {
    text += ", about " + DurationText(elapsed_seconds * static_cast<double>(total - done) / done) +
            " left";
  }
  return text;
}

ProgressLine::ProgressLine(std::string label, std::string unit, std::ostream* out, bool terminal)
    : label_(std::move(label)), unit_(std::move(unit)), out_(terminal ? out : nullptr) {}

double ProgressLine::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - started_).count();
}

void ProgressLine::Update(long long done, long long total, const std::string& detail) {
  if (out_ == nullptr) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const Clock::time_point now = Clock::now();
  if (drawn_ && done != total && now - last_drawn_ < std::chrono::milliseconds(200)) return;
  last_drawn_ = now;
  drawn_ = true;
  *out_ << "\r\033[K" << label_ << (detail.empty() ? "" : " (" + detail + ")") << ": "
        << ProgressText(done, total, unit_, elapsed_seconds()) << std::flush;
}

void ProgressLine::Finish() {
  if (out_ == nullptr) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) *out_ << "\r\033[K" << std::flush;
  drawn_ = false;
}

}  // namespace actsee::core
