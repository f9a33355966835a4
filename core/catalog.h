// The object catalog (docs/design.md section 3): the six types the robot tells
// apart by colour alone, with the geometry the occlusion model and the
// renderer need. Sizes in centimetres in the object's local frame.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace actsee::core {

// Adding a shape: docs/extending.md lists every file that handles the
// shapes one by one; the test shape_sites_are_listed fails until the new
// enumerator has its row in kShapeTraits and every file that names a shape
// is on that list.
enum class Shape { kBox, kCylinder };

// What code that does not draw or intersect a shape needs to know of it.
struct ShapeTraits {
  Shape shape;
  const char* name;  // in catalog files and catalog_json ("box")
  // Footprint a disc: turning the object about the vertical axis changes
  // nothing, so its theta carries no information (`tables fit
  // --tie-cylinder-theta` ties the theta rows of every round type).
  bool round;
};
inline constexpr std::array<ShapeTraits, 2> kShapeTraits{{
    {Shape::kBox, "box", false},
    {Shape::kCylinder, "cylinder", true},
}};
// The row of kShapeTraits for `shape`.
const ShapeTraits& TraitsOf(Shape shape);

// Which part of the object a colour covers, split at local y = 0.
enum class ColourRegion { kAll, kNegativeY, kPositiveY };

const char* ShapeName(Shape shape);
const char* ColourRegionName(ColourRegion region);
// The inverses of the names above; nullopt for a name that is none of them.
std::optional<Shape> ShapeFromName(const std::string& name);
std::optional<ColourRegion> ColourRegionFromName(const std::string& name);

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

// Two types that look alike from one side: the same shape and size, both
// two-tone, the same colour on one region and different colours on the
// other (the default catalog's pink_blue and yellow_blue share their blue
// half). A view of the shared region alone cannot tell them apart, which is
// the confusion the paper's story turns on; code that treats such a pair
// specially finds it here, never by name.
struct TwoTonePair {
  int first = 0, second = 0;                 // catalog indices, first < second
  ColourRegion shared = ColourRegion::kAll;  // the region coloured alike
};

class Catalog {
 public:
  Catalog() = default;
  // @throws InputError when the types are inconsistent (see Validate).
  explicit Catalog(std::vector<ObjectType> types);

  // The six types of docs/design.md section 3, identical to configs/catalog.yaml
  // (a test holds the two together). Lets the planner run without YAML.
  static Catalog Default();

  int size() const { return static_cast<int>(types_.size()); }
  // On a catalog that outlives the call, a reference into it; on a temporary
  // (`Catalog::Default().type(0)`), a copy, so that a `const&` bound to the
  // result extends its life instead of dangling.
  const ObjectType& type(int id) const& { return types_.at(id); }
  ObjectType type(int id) && { return std::move(types_.at(id)); }
  const std::vector<ObjectType>& types() const& { return types_; }
  std::vector<ObjectType> types() && { return std::move(types_); }
  std::optional<int> Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  // Every two-tone pair of the catalog, in index order.
  std::vector<TwoTonePair> TwoTonePairs() const;

  // Empty string when the catalog is valid; otherwise what is wrong, naming
  // the type index and field ("types[2].height_cm: must be > 0, got -1").
  static std::string Validate(const std::vector<ObjectType>& types);

 private:
  std::vector<ObjectType> types_;
};

// The shape class of every catalog type (one id per type, in catalog
// order): types of the same shape and the same length, width and height
// share one, so only their colours tell them apart. Ids 0, 1, ... in the
// order of each class's first type. The planner's classes of objects a view
// cannot tell apart by shape, and the confusion groups of the table fit
// (docs/tables.md "Confusable poses"), are these.
std::vector<int> ShapeClassOf(const Catalog& catalog);

}  // namespace actsee::core
