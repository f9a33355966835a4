// Shelf grid conversions and validation.
#include "core/shelf.h"

#include <cmath>

namespace actsee::core {

bool Shelf::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (!(depth_cm > 0.0)) return fail("depth_cm must be > 0");
  if (!(width_cm > 0.0)) return fail("width_cm must be > 0");
  if (!(height_cm > 0.0)) return fail("height_cm must be > 0");
  if (!(cell_cm > 0.0)) return fail("cell_cm must be > 0");
  if (cells_x <= 0) return fail("cells_x must be > 0");
  if (cells_y <= 0) return fail("cells_y must be > 0");
  if (theta_levels <= 0) return fail("theta_levels must be > 0");
  if (cells_x * cell_cm > depth_cm + 1e-9) {
    return fail("cells_x * cell_cm exceeds depth_cm");
  }
  if (cells_y * cell_cm > width_cm + 1e-9) {
    return fail("cells_y * cell_cm exceeds width_cm");
  }
  return true;
}

}  // namespace actsee::core
