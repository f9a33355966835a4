// An output must never destroy an input: every command compares
// each path it writes with each path it reads, by filesystem identity (links
// and "a/../b" seen through), before it writes anything.
#pragma once

#include <string>
#include <vector>

namespace actsee {

// A path a command reads or writes, with the option (or argument) that
// named it, for the message.
struct NamedPath {
  std::string option;
  std::string path;
};

// True when a and b name the same existing file or directory.
bool SameFile(const std::string& a, const std::string& b);

// Refuses an output that is one of the inputs, lies inside one (an input
// directory), or contains one (an output directory around an input). Paths
// that do not exist yet are compared through their nearest existing parent.
// @throws InputError "<output>: --out is the same file as --data c.h5 ...".
void CheckOutputApart(const NamedPath& output, const std::vector<NamedPath>& inputs);

}  // namespace actsee
