// Comparing outputs with inputs by identity (std::filesystem::equivalent).
#include "core/output_paths.h"

#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;

// p and the directories above it that exist, nearest first.
std::vector<fs::path> ExistingLineage(const std::string& p) {
  std::error_code ec;
  fs::path q = fs::absolute(fs::path(p), ec);
  std::vector<fs::path> out;
  if (ec) return out;
  while (true) {
    if (fs::exists(q, ec)) out.push_back(q);
    const fs::path parent = q.parent_path();
    if (parent == q || parent.empty()) break;
    q = parent;
  }
  return out;
}

bool Equivalent(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  const bool same = fs::equivalent(a, b, ec);
  return !ec && same;
}

}  // namespace

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && Equivalent(a, b);
}

void CheckOutputApart(const NamedPath& output, const std::vector<NamedPath>& inputs) {
  if (output.path.empty()) return;
  const std::vector<fs::path> out_lineage = ExistingLineage(output.path);
  const bool out_exists = !out_lineage.empty() && Equivalent(out_lineage.front(), output.path);
  for (const NamedPath& in : inputs) {
    std::error_code ec;
    if (in.path.empty() || !fs::exists(in.path, ec)) continue;
    const std::string named = in.option + " " + in.path;
    if (SameFile(output.path, in.path)) {
      throw InputError(output.path + ": " + output.option + " is the same file as the input " +
                       named + " (writing it would destroy the input; choose another output)");
    }
    for (const fs::path& above : out_lineage) {
      if (Equivalent(above, in.path)) {
        throw InputError(output.path + ": " + output.option + " lies inside the input " + named +
                         " (choose an output outside it)");
      }
    }
    if (!out_exists) continue;
    for (const fs::path& above : ExistingLineage(in.path)) {
      if (Equivalent(above, output.path)) {
        throw InputError(output.path + ": " + output.option + " contains the input " + named +
                         " (writing it could destroy the input; choose another output)");
      }
    }
  }
}

}  // namespace actsee
