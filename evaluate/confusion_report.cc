// Confusion by occlusion level and by visible fraction.
#include "evaluate/confusion_report.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace actsee::evaluate {
namespace {

std::string FormatBin(double lower, double upper, bool last) {
  return fmt::format("visib_fract [{:.1f}, {:.1f}{}", lower, upper, last ? ']' : ')');
}

GroupConfusion Summarise(std::string label, double lower, double upper,
                         const std::vector<LabelledPrediction>& predictions, int num_types,
                         const ConfusionOptions& options, std::uint64_t seed_offset) {
  GroupConfusion g;
  g.label = std::move(label);
  g.lower = lower;
  g.upper = upper;
  g.matrix = ConfusionMatrix(num_types);
  for (const LabelledPrediction& p : predictions) g.matrix.Add(p.true_type, p.predicted_type);
  g.accuracy = g.matrix.Accuracy();
  g.accuracy_ci = WilsonInterval(g.matrix.Correct(), g.matrix.Total(), options.z);
  g.macro_f1 = g.matrix.MacroF1();
  BootstrapOptions bootstrap = options.bootstrap;
  // Each group draws its own stream, so a group's interval does not depend
  // on which other groups exist.
  bootstrap.seed = options.bootstrap.seed + 0x9E3779B97F4A7C15ULL * (seed_offset + 1);
  g.macro_f1_ci = BootstrapMacroF1(predictions, num_types, bootstrap);
  return g;
}

void Finish(std::vector<CellAccuracy>& cells, double z) {
  for (CellAccuracy& c : cells) {
    c.accuracy = c.samples == 0 ? 0.0 : static_cast<double>(c.correct) / c.samples;
    c.ci = WilsonInterval(c.correct, c.samples, z);
  }
}

}  // namespace

int VisibilityBin(double visib_fract, int bins) {
  const int bin = static_cast<int>(std::floor(visib_fract * bins));
  return bin < 0 ? 0 : (bin >= bins ? bins - 1 : bin);
}

ConfusionReport MakeConfusionReport(const std::vector<ClassifiedCluster>& clusters,
                                    const std::vector<std::string>& type_names,
                                    const ConfusionOptions& options) {
  const int n = static_cast<int>(type_names.size());
  if (n < 1) throw InputError("confusion report: no type names");
  if (options.theta_levels < 1 || options.occlusion_levels < 1 || options.visibility_bins < 1) {
    throw InputError("confusion report: levels and bins must be positive");
  }
  if (clusters.empty()) throw InputError("confusion report: the test set has no clusters");
  const auto fail = [](std::size_t i, const std::string& field, double value,
                       const std::string& expected) {
    char v[32];
    std::snprintf(v, sizeof(v), "%g", value);
    throw InputError("cluster " + std::to_string(i) + ": " + field + " = " + v + ", expected " +
                     expected);
  };
  const std::string types_range = "0.." + std::to_string(n - 1);
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    const ClassifiedCluster& c = clusters[i];
    if (c.true_type < 0 || c.true_type >= n) fail(i, "type", c.true_type, types_range);
    if (c.predicted_type < 0 || c.predicted_type >= n) {
      fail(i, "predicted type", c.predicted_type, types_range);
    }
    if (c.theta_level < 0 || c.theta_level >= options.theta_levels) {
      fail(i, "theta_level", c.theta_level, "0.." + std::to_string(options.theta_levels - 1));
    }
    if (c.occlusion_level < 0 || c.occlusion_level >= options.occlusion_levels) {
      fail(i, "occlusion_level", c.occlusion_level,
           "0.." + std::to_string(options.occlusion_levels - 1));
    }
    if (!(c.visib_fract >= 0.0 && c.visib_fract <= 1.0)) {
      fail(i, "visib_fract", c.visib_fract, "a number in [0, 1]");
    }
  }

  ConfusionReport report;
  report.type_names = type_names;
  report.options = options;
  std::vector<LabelledPrediction> all;
  std::vector<std::vector<LabelledPrediction>> by_occl(options.occlusion_levels);
  std::vector<std::vector<LabelledPrediction>> by_vis(options.visibility_bins);
  report.by_type_theta.assign(static_cast<std::size_t>(n) * options.theta_levels, {});
  report.by_type_occlusion.assign(static_cast<std::size_t>(n) * options.occlusion_levels, {});
  all.reserve(clusters.size());
  for (const ClassifiedCluster& c : clusters) {
    const LabelledPrediction p{c.true_type, c.predicted_type, c.scene_id};
    all.push_back(p);
    by_occl[c.occlusion_level].push_back(p);
    by_vis[VisibilityBin(c.visib_fract, options.visibility_bins)].push_back(p);
    const int correct = c.true_type == c.predicted_type ? 1 : 0;
    CellAccuracy& tt =
        report.by_type_theta[static_cast<std::size_t>(c.true_type) * options.theta_levels +
                             c.theta_level];
    tt.samples += 1;
    tt.correct += correct;
    CellAccuracy& to =
        report.by_type_occlusion[static_cast<std::size_t>(c.true_type) * options.occlusion_levels +
                                 c.occlusion_level];
    to.samples += 1;
    to.correct += correct;
  }
  Finish(report.by_type_theta, options.z);
  Finish(report.by_type_occlusion, options.z);

  std::uint64_t stream = 0;
  report.overall = Summarise("all", 0.0, 1.0, all, n, options, stream++);
  for (int level = 0; level < options.occlusion_levels; ++level) {
    report.by_occlusion.push_back(Summarise("occlusion " + std::to_string(level), level, level,
                                            by_occl[level], n, options, stream++));
  }
  for (int bin = 0; bin < options.visibility_bins; ++bin) {
    const double lower = static_cast<double>(bin) / options.visibility_bins;
    const double upper = static_cast<double>(bin + 1) / options.visibility_bins;
    report.by_visibility.push_back(
        Summarise(FormatBin(lower, upper, bin + 1 == options.visibility_bins), lower, upper,
                  by_vis[bin], n, options, stream++));
  }
  return report;
}

}  // namespace actsee::evaluate
