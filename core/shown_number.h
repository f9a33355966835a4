// How an InputError's message shows a number, in one place for every reader
// that names a value out of range (core/camera.cc, core/shelf.cc, the
// dataset reader).
#pragma once

#include <cstdio>
#include <string>

namespace actsee {

// "%.9g": "nan", "inf", "-5", "0.4", "3e+38" (nine digits: a float32
// column's values read back whole).
inline std::string ShownNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace actsee
