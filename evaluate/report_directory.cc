// Whole-or-nothing report directories.
#include "evaluate/report_directory.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace actsee::evaluate {
namespace fs = std::filesystem;
namespace {

fs::path Parent(const fs::path& out) {
  const fs::path parent = out.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

fs::path Normalised(const std::string& out) {
  fs::path p(out);
  // "reports/x/" names the same directory as "reports/x".
  if (!p.has_filename()) p = p.parent_path();
  return p;
}

}  // namespace

void CheckReportDirectory(const std::string& out) {
  if (out.empty()) throw InputError("--out: an output directory is required");
  const fs::path path = Normalised(out);
  std::error_code ec;
  // Missing parents are created when the report is written (as `train
  // --out` and `pipeline --out` create theirs): what must hold now is that
  // the nearest one that exists is a directory we may write in.
  fs::path existing = Parent(path);
  while (!fs::exists(existing, ec) && existing.has_relative_path() &&
         existing != Parent(existing)) {
    existing = Parent(existing);
  }
  if (!fs::is_directory(existing, ec)) {
    throw InputError(out + ": cannot write report (" + existing.string() + " is not a directory)");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw InputError(out + ": cannot write report (" + existing.string() + ": " +
                     std::strerror(errno) + ")");
  }
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
    throw InputError(out + ": cannot write report (exists and is not a directory)");
  }
}

void WriteReportDirectory(const std::string& out, const std::vector<ReportFile>& files) {
  CheckReportDirectory(out);
  const fs::path path = Normalised(out);
  const std::string pid = std::to_string(static_cast<long>(::getpid()));
  const fs::path temp = path.string() + ".tmp-" + pid;
  std::error_code ec;
  fs::create_directories(Parent(path), ec);
  if (ec) {
    throw InputError(out + ": cannot write report (cannot create " + Parent(path).string() + ": " +
                     ec.message() + ")");
  }
  fs::remove_all(temp, ec);
  if (!fs::create_directory(temp, ec)) {
    throw InputError(out + ": cannot write report (" + ec.message() + ")");
  }
  const auto abandon = [&](const std::string& why) {
    std::error_code ignored;
    fs::remove_all(temp, ignored);
    throw InputError(out + ": cannot write report (" + why + ")");
  };
  for (const ReportFile& f : files) {
    if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == "." ||
        f.name == "..") {
      abandon("bad file name '" + f.name + "'");
    }
    std::ofstream stream(temp / f.name, std::ios::binary | std::ios::trunc);
    stream.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
    stream.flush();
    if (!stream) abandon(f.name + ": write failed");
  }
  if (fs::exists(path, ec)) {
    const fs::path old = path.string() + ".old-" + pid;
    fs::remove_all(old, ec);
    fs::rename(path, old, ec);
    if (ec) abandon("cannot move the old report aside: " + ec.message());
    fs::rename(temp, path, ec);
    if (ec) {
      std::error_code ignored;
      fs::rename(old, path, ignored);
      abandon(ec.message());
    }
    fs::remove_all(old, ec);
    return;
  }
  fs::rename(temp, path, ec);
  if (ec) abandon(ec.message());
}

std::string SixDigits(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

}  // namespace actsee::evaluate
