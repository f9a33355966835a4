// Implementation of the always-on invariant check of error.h.
#include "core/error.h"

#include <cstdio>
#include <cstdlib>

namespace actsee::internal {

void DemandFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "actsee: internal error at %s:%d: %s%s%s\n", file, line, condition,
               message.empty() ? "" : ": ", message.c_str());
  std::abort();
}

}  // namespace actsee::internal
