// Where the box stands (docs/tables.md, "Where the box stands: a probe"): the
// table conditions on (type, theta level, cell), averaging over the box's
// lateral place. Classifies every non-merged cluster of a calibration set
// with the colour SVM; prints one JSON object: per two-tone type, theta level
// and band of the lateral cell j = floor(y_cm / cell_cm), the clusters, the
// mean probability of the other two-tone type and its excess over the
// cluster's own (type, theta, cell) group mean, with SD / sqrt(n); also
// pooled over --thetas and over the other levels. /missed has no position.
// The SVM's own training set is refused (tables::LoadCalibrationSvm), as
// `tables fit` refuses it: its clusters would show the fit, not the confusion.
// Usage: bearing_probe --data CALIB.h5 --models DIR [--bands 2,13] [--thetas 7,8]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "datagen/world_json.h"
#include "models/colour_svm.h"
#include "tables/calibration_input.h"

namespace {

namespace dg = actsee::datagen;
using Json = nlohmann::ordered_json;

[[noreturn]] void Fail(const std::string& what) {
  std::cerr << "bearing_probe: " << what << "\n";
  std::exit(2);
}

struct Args {
  std::string data, models;
  std::vector<int> band_tops{2, 13};  // last j of each band but the last
  std::vector<int> thetas{7, 8};      // the pooled levels
};

// "2,13" -> {2, 13}: non-negative integers, strictly increasing.
std::vector<int> ParseList(const std::string& flag, const std::string& v) {
  std::vector<int> out;
  const char* p = v.c_str();
  while (true) {
    char* end = nullptr;
    const long x = std::strtol(p, &end, 10);
    if (end == p || x < 0 || x > 1000 || (!out.empty() && x <= out.back()) ||
        (*end != ',' && *end != '\0')) {
      Fail(flag + ": '" + v + "', expected increasing integers >= 0 separated by commas");
    }
    out.push_back(static_cast<int>(x));
    if (*end == '\0') return out;
    p = end + 1;
  }
}

Args ParseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag != "--data" && flag != "--models" && flag != "--bands" && flag != "--thetas") {
      Fail("unknown flag " + flag);
    }
    if (i + 1 >= argc) Fail(flag + ": expected a value");
    const std::string v = argv[++i];
    if (flag == "--data") a.data = v;
    if (flag == "--models") a.models = v;
    if (flag == "--bands") a.band_tops = ParseList(flag, v);
    if (flag == "--thetas") a.thetas = ParseList(flag, v);
  }
  if (a.data.empty()) Fail("--data: required (a calibration dataset)");
  if (a.models.empty()) Fail("--models: required (the model directory)");
  return a;
}

double Round(double x) { return std::round(x * 1e5) / 1e5; }

struct Moments {
  double n = 0.0, p = 0.0, r = 0.0, r2 = 0.0;  // count, sum p, sum and sum^2 of excess
  void Add(double x, double e) { n += 1.0, p += x, r += e, r2 += e * e; }
  Json ToJson() const {
    Json j;
    j["n"] = static_cast<std::int64_t>(n);
    if (n == 0.0) return j;
    j["p_other"] = Round(p / n);
    j["excess"] = Round(r / n);
    if (n > 1.0) {  // no SE for a single cluster
      j["se"] = Round(std::sqrt(std::max(0.0, (r2 - r * r / n) / (n - 1.0)) / n));
    }
    return j;
  }
};

// Per type, [theta level, then the pooled thetas, then the others][band].
struct Tally {
  int levels = 0, bands = 0;
  std::size_t merged = 0, counted = 0;  // two-tone clusters left out, counted
  std::vector<Moments> m;
  Moments& at(int k, int level, int b) { return m[(k * (levels + 2) + level) * bands + b]; }
};

// The two passes over the clusters; id: the two-tone types' catalog indexes.
Tally Count(const dg::ClusterTable& c, const std::vector<double>& proba, int k_types, const int* id,
            const actsee::core::Shelf& shelf, const Args& args) {
  // Pass 1: each (type, theta, cell) group's mean probability of the other type.
  using Key = std::tuple<int, int, int>;
  std::map<Key, std::pair<double, double>> group;  // sum p, n
  std::vector<int> which(c.rows(), -1);            // 0/1: a two-tone cluster counted
  Tally t;
  t.levels = shelf.theta_levels;
  t.bands = static_cast<int>(args.band_tops.size()) + 1;
  t.m.resize(2 * (t.levels + 2) * t.bands);
  for (std::size_t r = 0; r < c.rows(); ++r) {
    const int k = c.type[r] == id[0] ? 0 : c.type[r] == id[1] ? 1 : -1;
    if (k < 0) continue;
    t.merged += c.merged[r] != 0;
    if (c.merged[r] != 0) continue;
    which[r] = k;
    ++t.counted;
    auto& g = group[Key{k, c.theta_level[r], c.cell[r]}];
    g.first += proba[r * k_types + id[1 - k]];
    g.second += 1.0;
  }
  // Pass 2: per type, theta and band; and pooled.
  for (std::size_t r = 0; r < c.rows(); ++r) {
    const int k = which[r];
    if (k < 0) continue;
    const int theta = c.theta_level[r];
    const int j = static_cast<int>(std::floor(c.y_cm[r] / shelf.cell_cm));
    if (j < 0 || j >= shelf.cells_y) Fail(args.data + ": /clusters/y_cm outside the shelf");
    const auto& tops = args.band_tops;  // the band: the first whose top is >= j
    const int b = static_cast<int>(std::lower_bound(tops.begin(), tops.end(), j) - tops.begin());
    const auto& g = group[Key{k, theta, c.cell[r]}];
    const double p = proba[r * k_types + id[1 - k]];
    const double excess = p - g.first / g.second;
    t.at(k, theta, b).Add(p, excess);
    const bool in = std::find(args.thetas.begin(), args.thetas.end(), theta) != args.thetas.end();
    t.at(k, t.levels + (in ? 0 : 1), b).Add(p, excess);
  }
  return t;
}

// One line per field; a type's fields and its by_theta levels one a line.
void Print(const Json& out) {
  const char* sep = "{\n ";
  for (const auto& field : out.items()) {
    std::cout << sep << Json(field.key()).dump() << ": ";
    sep = ",\n ";
    if (!field.value().is_object()) {
      std::cout << field.value().dump();
      continue;
    }
    const char* sep2 = "{\n  ";
    for (const auto& part : field.value().items()) {
      std::cout << sep2 << Json(part.key()).dump() << ": ";
      sep2 = ",\n  ";
      if (part.key() != "by_theta") {
        std::cout << part.value().dump();
        continue;
      }
      const char* sep3 = "[\n   ";
      for (const Json& level : part.value()) {
        std::cout << sep3 << level.dump();
        sep3 = ",\n   ";
      }
      std::cout << "\n  ]";
    }
    std::cout << "\n }";
  }
  std::cout << "\n}\n";
}

}  // namespace

int main(int argc, char** argv) try {
  const Args args = ParseArgs(argc, argv);
  const dg::Dataset data = dg::ReadDataset(args.data);
  const dg::ClusterTable& c = data.clusters;
  actsee::models::ModelProvenance model;  // refuses the SVM's training set, as tables fit does
  const auto svm = actsee::tables::LoadCalibrationSvm(args.models, data, &model);
  const actsee::core::Shelf shelf =
      dg::ShelfFromJson(data.shelf_json, args.data + ": /@shelf_json");
  if (args.band_tops.back() >= shelf.cells_y - 1) {
    Fail("--bands: the last edge must be below " + std::to_string(shelf.cells_y - 1));
  }
  for (const int t : args.thetas) {
    if (t >= shelf.theta_levels) Fail("--thetas: " + std::to_string(t) + " is not a level");
  }
  const std::vector<std::string> names{"pink_blue", "yellow_blue"};
  int id[2];
  for (int k = 0; k < 2; ++k) {
    const auto& tn = data.type_names;
    id[k] = static_cast<int>(std::find(tn.begin(), tn.end(), names[k]) - tn.begin());
    if (id[k] == static_cast<int>(tn.size())) Fail(args.data + ": /@type_names has no " + names[k]);
  }
  const std::vector<double> proba = svm.PredictProba(c);
  Tally t = Count(c, proba, svm.num_types(), id, shelf, args);

  Json out;
  out["data"] = args.data;
  out["content_hash"] = data.content_hash;
  out["seed"] = data.seed;
  out["scenes"] = data.total_scenes;
  out["models"] = args.models;
  out["two_tone_clusters"] = t.counted;
  out["merged_left_out"] = t.merged;
  out["cell_cm"] = shelf.cell_cm;
  out["lateral_cell"] = "j = floor(y_cm / cell_cm), y_cm = (j + 0.5) * cell_cm, j in 0.." +
                        std::to_string(shelf.cells_y - 1);
  Json band_list = Json::array();
  for (int b = 0; b < t.bands; ++b) {
    const int lo = b == 0 ? 0 : args.band_tops[b - 1] + 1;
    const int hi = b + 1 < t.bands ? args.band_tops[b] : shelf.cells_y - 1;
    band_list.push_back(Json::array({lo, hi}));
  }
  out["bands"] = band_list;
  out["pooled_thetas"] = args.thetas;
  out["layout"] =
      "pooled (the pooled_thetas), other_thetas: [band]; by_theta: [theta level][band]; each "
      "{n: clusters, p_other: mean SVM probability of the other two-tone type, excess: mean of "
      "p_other minus its (type, theta, cell) group's mean over all bands, se: SD / sqrt(n)}";
  out["missed"] = "not split by band: the /missed rows carry no position";
  for (int k = 0; k < 2; ++k) {
    const auto row = [&](int level) {
      Json list = Json::array();
      for (int b = 0; b < t.bands; ++b) list.push_back(t.at(k, level, b).ToJson());
      return list;
    };
    Json type, by_theta = Json::array();
    type["other"] = names[1 - k];
    type["pooled"] = row(t.levels);
    type["other_thetas"] = row(t.levels + 1);
    for (int th = 0; th < t.levels; ++th) by_theta.push_back(row(th));
    type["by_theta"] = by_theta;
    out[names[k]] = type;
  }
  Print(out);
  return 0;
} catch (const actsee::InputError& e) {
  std::cerr << "bearing_probe: " << e.what() << "\n";
  return 2;
}
