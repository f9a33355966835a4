// The three tiers of errors (docs/style.md): ACTSEE_ASSERT for debug-only checks,
// ACTSEE_DEMAND for always-on invariants whose failure is a bug, and
// InputError for bad input from a user (a file, a flag, a config).
#pragma once

#include <stdexcept>
#include <string>

namespace actsee {

// Bad input from a user. The message names the file (when there is one), the
// field, the value and what was expected; the command line prints it as one
// line and exits 1.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

namespace internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& message);
}  // namespace internal

}  // namespace actsee

// Always-on invariant: aborts with file, line and condition when it fails.
#define ACTSEE_DEMAND(condition, message)                                          \
  do {                                                                             \
    if (!(condition)) {                                                            \
      ::actsee::internal::DemandFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                              \
  } while (false)

#ifdef NDEBUG
#define ACTSEE_ASSERT(condition) \
  do {                           \
  } while (false)
#else
#define ACTSEE_ASSERT(condition) ACTSEE_DEMAND(condition, "")
#endif
