// The built-in catalog and the catalog's consistency rules.
#include "core/catalog.h"

#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"

namespace actsee::core {

const ShapeTraits& TraitsOf(Shape shape) {
  for (const ShapeTraits& t : kShapeTraits) {
    if (t.shape == shape) return t;
  }
  ACTSEE_DEMAND(false, "a Shape without its row in kShapeTraits (core/catalog.h)");
  return kShapeTraits[0];
}

const char* ShapeName(Shape shape) { return TraitsOf(shape).name; }

const char* ColourRegionName(ColourRegion region) {
  switch (region) {
    case ColourRegion::kAll:
      return "all";
    case ColourRegion::kNegativeY:
      return "negative_y";
    case ColourRegion::kPositiveY:
      return "positive_y";
  }
  return "?";
}

std::optional<Shape> ShapeFromName(const std::string& name) {
  for (const ShapeTraits& t : kShapeTraits) {
    if (name == t.name) return t.shape;
  }
  return std::nullopt;
}

std::optional<ColourRegion> ColourRegionFromName(const std::string& name) {
  for (ColourRegion r : {ColourRegion::kAll, ColourRegion::kNegativeY, ColourRegion::kPositiveY}) {
    if (name == ColourRegionName(r)) return r;
  }
  return std::nullopt;
}

Catalog::Catalog(std::vector<ObjectType> types) : types_(std::move(types)) {
  const std::string why = Validate(types_);
  if (!why.empty()) throw InputError("catalog: " + why);
}

std::string Catalog::Validate(const std::vector<ObjectType>& types) {
  if (types.empty()) return "types: at least one object type is required";
  std::set<std::string> names;
  for (std::size_t i = 0; i < types.size(); ++i) {
    const ObjectType& t = types[i];
    std::ostringstream where;
    where << "types[" << i << "]";
    if (t.name.empty()) return where.str() + ".name: must not be empty";
    if (!names.insert(t.name).second) {
      return where.str() + ".name: duplicate name '" + t.name + "'";
    }
    auto positive = [&](double v, const char* field) -> std::string {
      if (std::isfinite(v) && v > 0.0) return "";
      std::ostringstream s;
      s << where.str() << " (" << t.name << ")." << field << ": must be a positive size in cm, got "
        << v;
      return s.str();
    };
    for (const std::string& why :
         {positive(t.length_cm, "length_cm"), positive(t.width_cm, "width_cm"),
          positive(t.height_cm, "height_cm")}) {
      if (!why.empty()) return why;
    }
    if (t.shape == Shape::kCylinder && t.length_cm != t.width_cm) {
      return where.str() + " (" + t.name +
             "): a cylinder's length_cm and width_cm are both its diameter";
    }
    if (t.colours.empty()) {
      return where.str() + " (" + t.name + ").colours: at least one colour";
    }
    bool all = false, neg = false, pos = false;
    for (const ColourPart& c : t.colours) {
      bool& seen = c.region == ColourRegion::kAll         ? all
                   : c.region == ColourRegion::kNegativeY ? neg
                                                          : pos;
      if (seen) {
        return where.str() + " (" + t.name + ").colours: region '" + ColourRegionName(c.region) +
               "' given twice";
      }
      seen = true;
    }
    if (all ? (neg || pos) : !(neg && pos)) {
      return where.str() + " (" + t.name +
             ").colours: give one 'all' colour, or one 'negative_y' and one "
             "'positive_y' colour";
    }
  }
  return "";
}

std::optional<int> Catalog::Find(const std::string& name) const {
  for (int i = 0; i < size(); ++i) {
    if (types_[i].name == name) return i;
  }
  return std::nullopt;
}

std::vector<std::string> Catalog::Names() const {
  std::vector<std::string> names;
  for (const ObjectType& t : types_) names.push_back(t.name);
  return names;
}

namespace {

// The colour of a two-tone type's region; nullopt for a single-colour type.
std::optional<std::array<std::uint8_t, 3>> RegionColour(const ObjectType& t, ColourRegion region) {
  for (const ColourPart& c : t.colours) {
    if (c.region == region) return c.rgb;
  }
  return std::nullopt;
}

}  // namespace

std::vector<TwoTonePair> Catalog::TwoTonePairs() const {
  std::vector<TwoTonePair> pairs;
  for (int a = 0; a < size(); ++a) {
    for (int b = a + 1; b < size(); ++b) {
      const ObjectType &x = types_[a], &y = types_[b];
      if (x.shape != y.shape || x.length_cm != y.length_cm || x.width_cm != y.width_cm ||
          x.height_cm != y.height_cm) {
        continue;
      }
      const auto xn = RegionColour(x, ColourRegion::kNegativeY),
                 yn = RegionColour(y, ColourRegion::kNegativeY);
      const auto xp = RegionColour(x, ColourRegion::kPositiveY),
                 yp = RegionColour(y, ColourRegion::kPositiveY);
      if (!xn || !yn || !xp || !yp) continue;      // a single-colour type
      if ((*xn == *yn) == (*xp == *yp)) continue;  // alike on both sides, or on neither
      pairs.push_back({a, b, *xn == *yn ? ColourRegion::kNegativeY : ColourRegion::kPositiveY});
    }
  }
  return pairs;
}

Catalog Catalog::Default() {
  using R = ColourRegion;
  const std::array<std::uint8_t, 3> pink{236, 96, 160}, blue{40, 90, 210}, yellow{235, 210, 40},
      orange{240, 130, 30}, green{60, 170, 70}, purple{130, 60, 170};
  std::vector<ObjectType> types = {
      {"pink_blue", Shape::kBox, 4, 6, 12, {{R::kNegativeY, pink}, {R::kPositiveY, blue}}},
      {"yellow_blue", Shape::kBox, 4, 6, 12, {{R::kNegativeY, yellow}, {R::kPositiveY, blue}}},
      {"orange_block", Shape::kBox, 6, 10, 10, {{R::kAll, orange}}},
      {"pink_cylinder", Shape::kCylinder, 5, 5, 11, {{R::kAll, pink}}},
      {"green_block", Shape::kBox, 4, 8, 8, {{R::kAll, green}}},
      {"purple_cup", Shape::kCylinder, 6, 6, 9, {{R::kAll, purple}}},
  };
  return Catalog(std::move(types));
}

std::vector<int> ShapeClassOf(const Catalog& catalog) {
  const int n = catalog.size();
  std::vector<int> shape_class(n, -1);
  int classes = 0;
  for (int t = 0; t < n; ++t) {
    if (shape_class[t] >= 0) continue;
    shape_class[t] = classes++;
    const ObjectType& a = catalog.type(t);
    for (int u = t + 1; u < n; ++u) {
      const ObjectType& b = catalog.type(u);
      if (shape_class[u] < 0 && a.shape == b.shape && a.length_cm == b.length_cm &&
          a.width_cm == b.width_cm && a.height_cm == b.height_cm) {
        shape_class[u] = shape_class[t];
      }
    }
  }
  return shape_class;
}

}  // namespace actsee::core
