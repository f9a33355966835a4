// The tool version stamped into every dataset, model manifest and table; it
// comes from project(VERSION) in the top-level CMakeLists.txt. The actsee::core
// target (and the pkg-config file) define ACTSEE_VERSION as the bare number
// (0.2.0), not a quoted string, and it is turned into text here: a quoted
// string in a -D flag does not survive every way of passing flags (the
// shell's `$(pkg-config --cflags ...)` keeps pkg-config's backslashes).
#pragma once

#ifndef ACTSEE_VERSION
#error "ACTSEE_VERSION is defined by the actsee::core target"
#endif

#define ACTSEE_VERSION_TEXT_(v) #v
#define ACTSEE_VERSION_TEXT(v) ACTSEE_VERSION_TEXT_(v)

namespace actsee {
inline constexpr const char* kVersion = ACTSEE_VERSION_TEXT(ACTSEE_VERSION);
}  // namespace actsee
