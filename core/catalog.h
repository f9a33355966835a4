// The object catalog (DESIGN.md section 3): the six types the robot tells
// apart by colour alone, with the geometry the occlusion model and the
// renderer need. Sizes in centimetres in the object's local frame.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace actsee::core {

enum class Shape { kBox, kCylinder };

// Which part of the object a colour covers, split at local y = 0.
enum class ColourRegion { kAll, kNegativeY, kPositiveY };

const char* ShapeName(Shape shape);
const char* ColourRegionName(ColourRegion region);

struct ColourPart {
  ColourRegion region = ColourRegion::kAll;
  std::array<std::uint8_t, 3> rgb{0, 0, 0};
};

struct ObjectType {
  std::string name;
  Shape shape = Shape::kBox;
  // Box: length along local x, width along local y. Cylinder: both equal the
  // diameter.
  double length_cm = 0.0;
  double width_cm = 0.0;
  double height_cm = 0.0;
  std::vector<ColourPart> colours;

  double diameter_cm() const { return length_cm; }
};

class Catalog {
 public:
  Catalog() = default;
  // @throws InputError when the types are inconsistent (see Validate).
  explicit Catalog(std::vector<ObjectType> types);

  // The six types of DESIGN.md section 3, identical to configs/catalog.yaml
  // (a test holds the two together). Lets the planner run without YAML.
  static Catalog Default();

  int size() const { return static_cast<int>(types_.size()); }
  const ObjectType& type(int id) const { return types_.at(id); }
  const std::vector<ObjectType>& types() const { return types_; }
  std::optional<int> Find(const std::string& name) const;
  std::vector<std::string> Names() const;

  // Empty string when the catalog is valid; otherwise what is wrong, naming
  // the type index and field ("types[2].height_cm: must be > 0, got -1").
  static std::string Validate(const std::vector<ObjectType>& types);

 private:
  std::vector<ObjectType> types_;
};

}  // namespace actsee::core
