// A report is a directory of files (JSON, CSV, PNG) that appears whole or
// not at all (docs/design.md section 9): every file is written into a temporary
// sibling directory, which is then renamed onto the destination.
#pragma once

#include <string>
#include <vector>

namespace actsee::evaluate {

struct ReportFile {
  std::string name;  // plain file name, no directory part
  std::string bytes;
};

// Writes the files into "<out>.tmp-<pid>" and renames that onto `out`. An
// existing `out` directory is replaced (moved aside, then removed), so a
// reader sees either the old report or the new one, never a mixture.
// Missing parent directories of `out` are created first, as every command
// whose --out is a directory does (train, render, pipeline).
// @throws InputError naming `out` when it cannot be written, when it exists
// and is not a directory, or when a file name has a directory part.
void WriteReportDirectory(const std::string& out, const std::vector<ReportFile>& files);

// Checks early (before a long computation) that `out` can be created, and
// creates nothing: the nearest of its parents that exists is a writable
// directory (the missing ones below it are created by WriteReportDirectory),
// and `out` is absent or a directory.
// @throws InputError naming `out` and the parent at fault otherwise.
void CheckReportDirectory(const std::string& out);

// A number in a report's CSV rows at six significant digits ("%.6g"): the
// posterior calibration's and the table-in-the-loop check's files.
std::string SixDigits(double x);

}  // namespace actsee::evaluate
