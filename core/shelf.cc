// Shelf grid conversions and validation.
#include "core/shelf.h"

#include <cmath>
#include <tuple>
#include <utility>

#include "core/shown_number.h"

namespace actsee::core {

// The bounds and why: every size in (0, kMaxShelfCm] (a shelf has an
// interior; the dataset reader bounds positions by it); cells and levels in
// 1..kMaxShelfCells and 1..kMaxThetaLevels (shelf.h); and the grid inside the
// interior, as every cell centre is a place an object may stand.
bool Shelf::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  for (const auto& [key, v] : {std::pair<const char*, double>{"depth_cm", depth_cm},
                               std::pair<const char*, double>{"width_cm", width_cm},
                               std::pair<const char*, double>{"height_cm", height_cm},
                               std::pair<const char*, double>{"cell_cm", cell_cm}}) {
    if (!(v > 0.0 && v <= kMaxShelfCm)) {
      return fail(std::string(key) + ": must be in (0, " + ShownNumber(kMaxShelfCm) + "], got " +
                  ShownNumber(v));
    }
  }
  for (const auto& [key, n, hi] :
       {std::tuple<const char*, int, int>{"cells_x", cells_x, kMaxShelfCells},
        std::tuple<const char*, int, int>{"cells_y", cells_y, kMaxShelfCells},
        std::tuple<const char*, int, int>{"theta_levels", theta_levels, kMaxThetaLevels}}) {
    if (n < 1 || n > hi) {
      return fail(std::string(key) + ": must be in 1.." + std::to_string(hi) + ", got " +
                  std::to_string(n));
    }
  }
  if (cells_x * cell_cm > depth_cm + 1e-9) {
    return fail("cells_x: cells_x * cell_cm = " + ShownNumber(cells_x * cell_cm) +
                " exceeds depth_cm = " + ShownNumber(depth_cm));
  }
  if (cells_y * cell_cm > width_cm + 1e-9) {
    return fail("cells_y: cells_y * cell_cm = " + ShownNumber(cells_y * cell_cm) +
                " exceeds width_cm = " + ShownNumber(width_cm));
  }
  return true;
}

}  // namespace actsee::core
