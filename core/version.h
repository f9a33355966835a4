// The tool version stamped into every dataset, model manifest and table; it
// comes from project(VERSION) in the top-level CMakeLists.txt.
#pragma once

#ifndef ACTSEE_VERSION
#error "ACTSEE_VERSION is defined by the actsee::core target"
#endif

namespace actsee {
inline constexpr const char* kVersion = ACTSEE_VERSION;
}  // namespace actsee
