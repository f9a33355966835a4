// How correlated are two looks at one view? The look concentration a of the
// table (tables/concentration.h) is fitted on the calibration set's spread
// across views, one render per scene, so it holds each render's sensor
// noise; the perception loop's repeated looks at an unchanged view re-render
// it (new lighting and noise) and classify again. This renders each sampled
// scene L times (look 1 is the datagen scene itself: with the calibration
// seed, the calibration set's scene), classifies every cluster with the
// SVM, and prints per true type and writes per row (true type, theta level,
// cell) the across-view a of look 1 alone (FitConcentrations) and the
// within-view pair a (EstimateConcentrationFromPairs), each pooled and per
// row (raw, and shrunk as the table stores it), and the probability that two
// readings drawn at one view agree: its expectation x . x' over look pairs,
// a sampled count, and what each row's a predicts, (a ||m||^2 + 1)/(a + 1).
// A view is an object whose every look has a non-merged sample (a cluster
// matched to it, or none: "not seen"); a look with several clusters of the
// object uses their mean vector. Deterministic for a seed, any thread count.
// Usage: look_repeat_probe --models DIR [--config datagen.yaml] [--scenes 3000]
//        [--looks 2] [--seed 2202] [--out rows.csv] [--threads 0]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/parallel_for.h"
#include "core/region_occlusion.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"
#include "tables/calibration_input.h"
#include "tables/concentration.h"
#include "tables/look_pairs.h"

namespace {

namespace dg = actsee::datagen;
namespace tb = actsee::tables;

struct Args {
  std::string models, config, out;
  int scenes = 3000, looks = 2, threads = 0;
  std::uint64_t seed = 2202;  // the pipeline's calibration seed
};

[[noreturn]] void Fail(const std::string& what) {
  std::cerr << "look_repeat_probe: " << what << "\n";
  std::exit(2);
}

Args ParseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) Fail(flag + ": expected a value");
    const std::string v = argv[++i];
    char* end = nullptr;
    const auto number = [&](long long lo) {
      const long long x = std::strtoll(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || x < lo) {
        Fail(flag + ": '" + v + "', expected an integer >= " + std::to_string(lo));
      }
      return x;
    };
    if (flag == "--models") {
      a.models = v;
    } else if (flag == "--config") {
      a.config = v;
    } else if (flag == "--out") {
      a.out = v;
    } else if (flag == "--scenes") {
      a.scenes = static_cast<int>(number(1));
    } else if (flag == "--looks") {
      a.looks = static_cast<int>(number(2));
    } else if (flag == "--threads") {
      a.threads = static_cast<int>(number(0));
    } else if (flag == "--seed") {
      a.seed = static_cast<std::uint64_t>(number(0));
    } else {
      Fail("unknown flag " + flag);
    }
  }
  if (a.models.empty()) Fail("--models: required (the model directory)");
  return a;
}

int Draw(const double* p, int k, std::mt19937_64& rng) {
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  double c = 0.0;
  for (int t = 0; t < k; ++t) {
    c += p[t];
    if (u < c) return t;
  }
  return k - 1;
}

// Per row or per type: the sums behind the agreement columns.
struct Agreement {
  double pairs = 0.0, expected = 0.0, sampled = 0.0, across = 0.0, pair = 0.0;
  void Add(const tb::RepeatedView& v, int agreed, double m2, double a_across, double a_pair,
           int k) {
    const int looks = static_cast<int>(v.looks.size()) / k;
    for (int l = 0; l < looks; ++l) {
      for (int m = l + 1; m < looks; ++m) {
        double dot = 0.0;
        for (int u = 0; u < k; ++u) dot += v.looks[l * k + u] * v.looks[m * k + u];
        expected += dot;
        pairs += 1.0;
        across += (a_across * m2 + 1.0) / (a_across + 1.0);
        pair += (a_pair * m2 + 1.0) / (a_pair + 1.0);
      }
    }
    sampled += agreed;
  }
};

// The rendered looks (tables/look_pairs.h) and, per view, the look pairs
// whose readings, drawn from the looks' vectors, agree.
struct SceneResult {
  tb::LookPairs pairs;
  std::vector<int> agreements;
};

SceneResult RunScenes(const dg::World& world, const dg::DatagenConfig& config,
                      const actsee::models::ColourSvm& svm, const tb::TableShape& shape,
                      const Args& args) {
  tb::LookPairOptions o;
  o.scenes = args.scenes;
  o.looks = args.looks;
  o.threads = args.threads;
  SceneResult r;
  r.pairs = tb::RenderLookPairs(world, config, args.seed, svm, shape, o);
  const int k = shape.outcomes();
  std::int64_t scene = -1;
  std::mt19937_64 draw;
  for (std::size_t i = 0; i < r.pairs.views.size(); ++i) {
    if (r.pairs.view_scene[i] != scene) {
      scene = r.pairs.view_scene[i];
      std::seed_seq seq{static_cast<std::uint32_t>(args.seed), static_cast<std::uint32_t>(scene),
                        0x5eadu};
      draw.seed(seq);  // the sampled readings of the scene's views
    }
    const tb::RepeatedView& v = r.pairs.views[i];
    std::vector<int> reading(args.looks);
    for (int l = 0; l < args.looks; ++l) reading[l] = Draw(&v.looks[l * k], k, draw);
    int agreed = 0;
    for (int l = 0; l < args.looks; ++l) {
      for (int m = l + 1; m < args.looks; ++m) agreed += reading[l] == reading[m];
    }
    r.agreements.push_back(agreed);
  }
  return r;
}

// Both estimators, raw (no shrinkage) and as the table stores them, and the
// agreement sums per row and per type over the views of rows with >= 2 views
// (a row's ||m||^2 is the pair moments' 1 - room).
struct Estimates {
  tb::ConcentrationFit across, across_raw, pair, pair_raw;
  std::vector<Agreement> by_row, by_type;
};

Estimates Estimate(const SceneResult& result, const tb::TableShape& shape) {
  const tb::LookPairs& all = result.pairs;
  tb::ValidateClusters(all.look1, shape);
  const tb::ConcentrationOptions shrunk;
  tb::ConcentrationOptions raw;
  raw.prior_samples = 0.0;
  Estimates e;
  e.across = tb::FitConcentrations(all.look1, shape, shrunk);
  e.across_raw = tb::FitConcentrations(all.look1, shape, raw);
  e.pair = tb::EstimateConcentrationFromPairs(all.views, shape, shrunk);
  e.pair_raw = tb::EstimateConcentrationFromPairs(all.views, shape, raw);
  e.by_row.resize(shape.rows());
  e.by_type.resize(shape.num_types);
  for (std::size_t i = 0; i < all.views.size(); ++i) {
    const tb::RepeatedView& v = all.views[i];
    const std::size_t row = shape.RowIndex(v.true_type, v.theta_level, v.cell);
    if (e.pair.rows[row].samples < 2) continue;
    const double m2 = 1.0 - e.pair.rows[row].room;
    const double aa = e.across.concentrations[row], ap = e.pair.concentrations[row];
    e.by_row[row].Add(v, result.agreements[i], m2, aa, ap, shape.outcomes());
    e.by_type[v.true_type].Add(v, result.agreements[i], m2, aa, ap, shape.outcomes());
  }
  return e;
}

void PrintSummary(const tb::LookPairs& all, const Estimates& e, const tb::TableShape& shape,
                  const actsee::core::Catalog& catalog, const Args& args) {
  std::cout << "look_repeat_probe: scenes " << args.scenes << ", looks " << args.looks << ", seed "
            << args.seed << "; objects " << all.objects << ", views " << all.views.size()
            << " (left out: " << all.merged_only << " objects with a look of merged clusters only; "
            << all.split_looks << " looks of split objects, their mean vector)\n";
  std::cout << "type            look1_n   views  a_across    a_pair   pairs  agree_exp  "
               "agree_smp  pred_across  pred_pair\n";
  char line[256];
  for (int t = 0; t < shape.num_types; ++t) {
    std::size_t n1 = 0, nv = 0;
    const std::size_t first = shape.RowIndex(t, 0, 0);
    for (int r = 0; r < shape.theta_levels * shape.cells(t); ++r) {
      n1 += e.across.rows[first + r].samples;
      nv += e.pair.rows[first + r].samples;
    }
    const Agreement& g = e.by_type[t];
    const double p = std::max(g.pairs, 1.0);
    std::snprintf(line, sizeof line,
                  "%-14s %8zu %7zu %9.6g %9.6g %7.0f %10.4f %10.4f %12.4f %10.4f\n",
                  catalog.type(t).name.c_str(), n1, nv, e.across.pooled[t], e.pair.pooled[t],
                  g.pairs, g.expected / p, g.sampled / p, g.across / p, g.pair / p);
    std::cout << line;
  }
}

void WriteCsv(const std::string& path, const Estimates& e, const tb::TableShape& shape,
              const actsee::core::Catalog& catalog) {
  std::ofstream csv(path);
  if (!csv) Fail(path + ": cannot open for writing");
  csv << "type,theta_level,cell,look1_samples,a_across_raw,a_across,views,a_pair_raw,a_pair,"
         "m_norm2,pairs,agree_expected,agree_sampled,agree_pred_across,agree_pred_pair\n";
  for (int t = 0; t < shape.num_types; ++t) {
    for (int th = 0; th < shape.theta_levels; ++th) {
      for (int c = 0; c < shape.cells(t); ++c) {
        const std::size_t r = shape.RowIndex(t, th, c);
        const Agreement& g = e.by_row[r];
        const tb::RowSpread& pr = e.pair.rows[r];
        const double p = std::max(g.pairs, 1.0);
        csv << catalog.type(t).name << "," << th << ","
            << actsee::core::CellLabel(shape.schemes[t], c) << "," << e.across.rows[r].samples
            << "," << e.across_raw.concentrations[r] << "," << e.across.concentrations[r] << ","
            << pr.samples << "," << e.pair_raw.concentrations[r] << "," << e.pair.concentrations[r]
            << "," << (pr.samples >= 2 ? 1.0 - pr.room : 0.0) << "," << g.pairs << ","
            << g.expected / p << "," << g.sampled / p << "," << g.across / p << "," << g.pair / p
            << "\n";
      }
    }
  }
  if (!csv.flush()) Fail(path + ": write failed");
}

}  // namespace

int main(int argc, char** argv) try {
  const Args args = ParseArgs(argc, argv);
  const dg::World world;
  const dg::DatagenConfig config = args.config.empty()
                                       ? dg::ParseDatagenConfig(dg::DefaultConfigYaml(), "defaults")
                                       : dg::LoadDatagenConfig(args.config);
  const actsee::models::ColourSvm svm =
      actsee::models::ColourSvm::Load(args.models, config.features);
  const tb::TableShape shape = tb::ShapeForCatalog(world.catalog, world.shelf.theta_levels);
  const SceneResult all = RunScenes(world, config, svm, shape, args);
  const Estimates e = Estimate(all, shape);
  PrintSummary(all.pairs, e, shape, world.catalog, args);
  if (!args.out.empty()) WriteCsv(args.out, e, shape, world.catalog);
  return 0;
} catch (const actsee::InputError& e) {
  std::cerr << "look_repeat_probe: " << e.what() << "\n";
  return 2;
}
