// JSON, CSV and PNG files of the three evaluation reports.
#include "evaluate/report_files.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/version.h"
#include "evaluate/plot.h"

namespace actsee::evaluate {
namespace {

using nlohmann::json;

ReportFile Png(const std::string& name, const std::vector<unsigned char>& bytes) {
  return {name, std::string(bytes.begin(), bytes.end())};
}

json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json IntervalJson(const Interval& i) { return json::array({Number(i.lower), Number(i.upper)}); }

json MatrixJson(const std::vector<std::int64_t>& counts, int n) {
  json rows = json::array();
  for (int t = 0; t < n; ++t) {
    json row = json::array();
    for (int p = 0; p < n; ++p) row.push_back(counts[static_cast<std::size_t>(t) * n + p]);
    rows.push_back(row);
  }
  return rows;
}

json NormalisedJson(const std::vector<double>& values, int n) {
  json rows = json::array();
  for (int t = 0; t < n; ++t) {
    json row = json::array();
    for (int p = 0; p < n; ++p) row.push_back(Number(values[static_cast<std::size_t>(t) * n + p]));
    rows.push_back(row);
  }
  return rows;
}

json GroupJson(const GroupConfusion& g) {
  const int n = g.matrix.num_types();
  return json{{"label", g.label},
              {"lower", g.lower},
              {"upper", g.upper},
              {"samples", g.matrix.Total()},
              {"accuracy", g.accuracy},
              {"accuracy_ci95", IntervalJson(g.accuracy_ci)},
              {"macro_f1", g.macro_f1},
              {"macro_f1_ci95", IntervalJson(g.macro_f1_ci)},
              {"per_type_f1", g.matrix.PerTypeF1()},
              {"counts", MatrixJson(g.matrix.counts(), n)},
              {"row_normalised", NormalisedJson(g.matrix.RowNormalised(), n)}};
}

json CellJson(const CellAccuracy& c) {
  return json{{"samples", c.samples},
              {"correct", c.correct},
              {"accuracy", c.accuracy},
              {"ci95", IntervalJson(c.ci)}};
}

json ProvenanceJson(const Provenance& p) {
  json out = json::object();
  for (const auto& [k, v] : p) {
    if (k == kOnTrainingData || k == kOnCalibrationData || k == kCalibrationOnTrainingData) {
      out[k] = v == "true";
    } else {
      out[k] = v;
    }
  }
  out["tool_version"] = kVersion;
  return out;
}

std::string Dump(const json& j) { return j.dump(2) + "\n"; }

void ConfusionCsv(std::ostringstream& csv, const std::vector<GroupConfusion>& groups,
                  const std::vector<std::string>& names) {
  csv << "group,lower,upper,true_type,predicted_type,count,row_normalised\n";
  const int n = static_cast<int>(names.size());
  for (const GroupConfusion& g : groups) {
    const std::vector<double> norm = g.matrix.RowNormalised();
    for (int t = 0; t < n; ++t) {
      for (int p = 0; p < n; ++p) {
        csv << CsvField(g.label) << ',' << CsvNumber(g.lower) << ',' << CsvNumber(g.upper) << ','
            << names[t] << ',' << names[p] << ',' << g.matrix.Count(t, p) << ','
            << CsvNumber(norm[static_cast<std::size_t>(t) * n + p]) << '\n';
      }
    }
  }
}

void GroupCsvRows(std::ostringstream& csv, const std::string& kind,
                  const std::vector<GroupConfusion>& groups) {
  for (const GroupConfusion& g : groups) {
    csv << kind << ',' << CsvField(g.label) << ',' << CsvNumber(g.lower) << ','
        << CsvNumber(g.upper) << ',' << g.matrix.Total() << ',' << CsvNumber(g.accuracy) << ','
        << CsvNumber(g.accuracy_ci.lower) << ',' << CsvNumber(g.accuracy_ci.upper) << ','
        << CsvNumber(g.macro_f1) << ',' << CsvNumber(g.macro_f1_ci.lower) << ','
        << CsvNumber(g.macro_f1_ci.upper) << '\n';
  }
}

HeatmapGridSpec ConfusionGrid(const std::string& title, const std::vector<GroupConfusion>& groups,
                              const std::vector<std::string>& names) {
  HeatmapGridSpec spec;
  spec.title = title;
  spec.row_axis = "true type";
  spec.col_axis = "most likely type (SVM); each row sums to 1";
  spec.row_labels = names;
  spec.col_labels = names;
  const int n = static_cast<int>(names.size());
  for (const GroupConfusion& g : groups) {
    Heatmap h;
    // The grid's title names the breakdown; each map shows its range.
    std::string label = g.label;
    const std::string prefix = "visib_fract ";
    if (label.compare(0, prefix.size(), prefix) == 0) label = label.substr(prefix.size());
    h.title = label + "  (n=" + std::to_string(g.matrix.Total()) + ", acc " +
              (g.matrix.Total() == 0 ? std::string("-") : fmt::format("{:.2f}", g.accuracy)) + ")";
    h.rows = n;
    h.cols = n;
    h.values = g.matrix.RowNormalised();
    for (int t = 0; t < n; ++t) {
      if (g.matrix.RowTotal(t) == 0) {
        for (int p = 0; p < n; ++p) h.values[static_cast<std::size_t>(t) * n + p] = std::nan("");
      }
    }
    spec.maps.push_back(std::move(h));
  }
  return spec;
}

// Accuracy against a group index, one line per type plus "all" with its
// Wilson band.
LinePlotSpec AccuracyLines(const ConfusionReport& r, const std::vector<GroupConfusion>& groups,
                           bool occlusion, const std::string& title, const std::string& x_label) {
  LinePlotSpec spec;
  spec.title = title;
  spec.x_label = x_label;
  spec.y_label = "accuracy (argmax type = true type)";
  spec.y_min = 0.0;
  spec.y_max = 1.0;
  const int n = static_cast<int>(r.type_names.size());
  const int groups_n = static_cast<int>(groups.size());
  const auto x_of = [&](int g) {
    return occlusion ? static_cast<double>(g) : 0.5 * (groups[g].lower + groups[g].upper);
  };
  Series all;
  all.name = "all types (95% CI)";
  all.emphasis = true;
  for (int g = 0; g < groups_n; ++g) {
    all.x.push_back(x_of(g));
    const bool empty = groups[g].matrix.Total() == 0;
    all.y.push_back(empty ? std::nan("") : groups[g].accuracy);
    all.lower.push_back(groups[g].accuracy_ci.lower);
    all.upper.push_back(groups[g].accuracy_ci.upper);
  }
  for (int t = 0; t < n; ++t) {
    Series s;
    s.name = r.type_names[t];
    for (int g = 0; g < groups_n; ++g) {
      s.x.push_back(x_of(g));
      const std::int64_t samples = groups[g].matrix.RowTotal(t);
      s.y.push_back(samples == 0 ? std::nan("")
                                 : static_cast<double>(groups[g].matrix.Count(t, t)) / samples);
    }
    spec.series.push_back(std::move(s));
  }
  spec.series.push_back(std::move(all));
  if (occlusion) {
    for (int g = 0; g < groups_n; ++g) spec.x_ticks.push_back(g);
  } else {
    for (int g = 0; g <= groups_n; ++g) spec.x_ticks.push_back(static_cast<double>(g) / groups_n);
  }
  return spec;
}

}  // namespace

std::string CsvField(const std::string& value) {
  if (value.find_first_of(",\"\n\r") == std::string::npos) return value;
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvNumber(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  // Prefer the shortest form that reads back exactly.
  for (int digits = 6; digits < 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof(shorter), "%.*g", digits, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return buffer;
}

namespace {

// confusion.json.
ReportFile ConfusionJsonFile(const ConfusionReport& r, const Provenance& provenance) {
  const int n = static_cast<int>(r.type_names.size());
  json j;
  j["report"] = "confusion";
  j["provenance"] = ProvenanceJson(provenance);
  j["type_names"] = r.type_names;
  j["intervals"] = {
      {"accuracy", "Wilson score, 95%"},
      {"macro_f1", "percentile bootstrap over scenes, 95%, " +
                       std::to_string(r.options.bootstrap.replicates) + " replicates, seed " +
                       std::to_string(r.options.bootstrap.seed)}};
  j["overall"] = GroupJson(r.overall);
  for (const GroupConfusion& g : r.by_occlusion) j["by_occlusion"].push_back(GroupJson(g));
  for (const GroupConfusion& g : r.by_visibility) j["by_visibility"].push_back(GroupJson(g));
  json tt = json::array(), to = json::array();
  for (int t = 0; t < n; ++t) {
    json row_tt = json::array(), row_to = json::array();
    for (int th = 0; th < r.options.theta_levels; ++th)
      row_tt.push_back(CellJson(r.TypeTheta(t, th)));
    for (int o = 0; o < r.options.occlusion_levels; ++o)
      row_to.push_back(CellJson(r.TypeOcclusion(t, o)));
    tt.push_back(row_tt);
    to.push_back(row_to);
  }
  j["accuracy_by_type_theta"] = tt;
  j["accuracy_by_type_occlusion"] = to;
  return {"confusion.json", Dump(j)};
}

// The five CSV files.
void AddConfusionCsvFiles(const ConfusionReport& r, std::vector<ReportFile>* out) {
  const int n = static_cast<int>(r.type_names.size());
  std::vector<ReportFile>& files = *out;
  std::ostringstream by_occl, by_vis, groups, type_theta, type_occl;
  ConfusionCsv(by_occl, r.by_occlusion, r.type_names);
  ConfusionCsv(by_vis, r.by_visibility, r.type_names);
  groups << "breakdown,group,lower,upper,samples,accuracy,accuracy_ci_lower,accuracy_ci_upper,"
            "macro_f1,macro_f1_ci_lower,macro_f1_ci_upper\n";
  GroupCsvRows(groups, "all", {r.overall});
  GroupCsvRows(groups, "occlusion_level", r.by_occlusion);
  GroupCsvRows(groups, "visib_fract", r.by_visibility);
  type_theta << "type,theta_level,samples,correct,accuracy,ci_lower,ci_upper\n";
  type_occl << "type,occlusion_level,samples,correct,accuracy,ci_lower,ci_upper\n";
  for (int t = 0; t < n; ++t) {
    for (int th = 0; th < r.options.theta_levels; ++th) {
      const CellAccuracy& c = r.TypeTheta(t, th);
      type_theta << r.type_names[t] << ',' << th << ',' << c.samples << ',' << c.correct << ','
                 << CsvNumber(c.accuracy) << ',' << CsvNumber(c.ci.lower) << ','
                 << CsvNumber(c.ci.upper) << '\n';
    }
    for (int o = 0; o < r.options.occlusion_levels; ++o) {
      const CellAccuracy& c = r.TypeOcclusion(t, o);
      type_occl << r.type_names[t] << ',' << o << ',' << c.samples << ',' << c.correct << ','
                << CsvNumber(c.accuracy) << ',' << CsvNumber(c.ci.lower) << ','
                << CsvNumber(c.ci.upper) << '\n';
    }
  }
  files.push_back({"confusion_by_occlusion.csv", by_occl.str()});
  files.push_back({"confusion_by_visibility.csv", by_vis.str()});
  files.push_back({"accuracy_by_group.csv", groups.str()});
  files.push_back({"accuracy_by_type_theta.csv", type_theta.str()});
  files.push_back({"accuracy_by_type_occlusion.csv", type_occl.str()});
}

// The five pictures.
void AddConfusionPngFiles(const ConfusionReport& r, std::vector<ReportFile>* out) {
  const int n = static_cast<int>(r.type_names.size());
  std::vector<ReportFile>& files = *out;
  files.push_back(Png("confusion_by_occlusion.png",
                      DrawHeatmapGrid(ConfusionGrid("Confusion by model occlusion level (eq. 2)",
                                                    r.by_occlusion, r.type_names))));
  files.push_back(Png("confusion_by_visibility.png",
                      DrawHeatmapGrid(ConfusionGrid("Confusion by rendered visible fraction",
                                                    r.by_visibility, r.type_names))));
  files.push_back(
      Png("accuracy_by_occlusion.png",
          DrawLinePlot(AccuracyLines(r, r.by_occlusion, true, "Accuracy against occlusion level",
                                     "model occlusion level (eq. 2)"))));
  files.push_back(
      Png("accuracy_by_visibility.png",
          DrawLinePlot(AccuracyLines(r, r.by_visibility, false, "Accuracy against visible fraction",
                                     "visib_fract (bin centre)"))));
  HeatmapGridSpec theta;
  theta.title = "Accuracy per type and orientation";
  theta.row_axis = "true type";
  theta.col_axis = "theta level (36 degrees each); grey: no samples";
  theta.row_labels = r.type_names;
  for (int th = 0; th < r.options.theta_levels; ++th)
    theta.col_labels.push_back(std::to_string(th));
  Heatmap h;
  h.title = "all occlusion levels";
  h.rows = n;
  h.cols = r.options.theta_levels;
  for (int t = 0; t < n; ++t) {
    for (int th = 0; th < r.options.theta_levels; ++th) {
      const CellAccuracy& c = r.TypeTheta(t, th);
      h.values.push_back(c.samples == 0 ? std::nan("") : c.accuracy);
    }
  }
  theta.maps.push_back(std::move(h));
  files.push_back(Png("accuracy_by_type_theta.png", DrawHeatmapGrid(theta)));
}

}  // namespace

std::vector<ReportFile> ConfusionReportFiles(const ConfusionReport& r,
                                             const Provenance& provenance) {
  std::vector<ReportFile> files{ConfusionJsonFile(r, provenance)};
  AddConfusionCsvFiles(r, &files);
  AddConfusionPngFiles(r, &files);
  return files;
}

std::vector<ReportFile> PositionReportFiles(const PositionReport& r, const Provenance& provenance) {
  const auto errors = [](const PositionErrors& e) {
    return json{{"mae_cm", e.mae_cm}, {"rmse_cm", e.rmse_cm}, {"in_cell", e.in_cell}};
  };
  const auto group = [&](const PositionGroup& g) {
    return json{{"level", g.level},
                {"samples", g.samples},
                {"model", errors(g.model)},
                {"centroid", errors(g.centroid)}};
  };
  json j;
  j["report"] = "position";
  j["provenance"] = ProvenanceJson(provenance);
  j["cell_cm"] = r.options.cell_cm;
  j["error"] = "Euclidean distance in the shelf's x-y plane, cm";
  j["overall"] = group(r.overall);
  for (const PositionGroup& g : r.by_occlusion) j["by_occlusion"].push_back(group(g));
  std::ostringstream csv;
  csv << "occlusion_level,samples,model_mae_cm,model_rmse_cm,model_in_cell,centroid_mae_cm,"
         "centroid_rmse_cm,centroid_in_cell\n";
  std::vector<PositionGroup> rows = r.by_occlusion;
  rows.push_back(r.overall);
  for (const PositionGroup& g : rows) {
    csv << (g.level < 0 ? std::string("all") : std::to_string(g.level)) << ',' << g.samples << ','
        << CsvNumber(g.model.mae_cm) << ',' << CsvNumber(g.model.rmse_cm) << ','
        << CsvNumber(g.model.in_cell) << ',' << CsvNumber(g.centroid.mae_cm) << ','
        << CsvNumber(g.centroid.rmse_cm) << ',' << CsvNumber(g.centroid.in_cell) << '\n';
  }
  LinePlotSpec err, cell;
  err.title = "Position error against occlusion level";
  err.x_label = "model occlusion level (eq. 2)";
  err.y_label = "error in x-y (cm)";
  err.y_min = 0.0;
  cell.title = "Estimates in the object's grid cell";
  cell.x_label = err.x_label;
  cell.y_label = "share in the right cell";
  cell.y_min = 0.0;
  cell.y_max = 1.0;
  Series s[4] = {{"regressor MAE", {}, {}, {}, {}},
                 {"regressor RMSE", {}, {}, {}, {}},
                 {"centroid MAE", {}, {}, {}, {}},
                 {"centroid RMSE", {}, {}, {}, {}}};
  Series c[2] = {{"regressor", {}, {}, {}, {}}, {"centroid", {}, {}, {}, {}}};
  for (const PositionGroup& g : r.by_occlusion) {
    const double nan = std::nan("");
    const bool empty = g.samples == 0;
    const double values[4] = {g.model.mae_cm, g.model.rmse_cm, g.centroid.mae_cm,
                              g.centroid.rmse_cm};
    for (int k = 0; k < 4; ++k) {
      s[k].x.push_back(g.level);
      s[k].y.push_back(empty ? nan : values[k]);
    }
    c[0].x.push_back(g.level);
    c[0].y.push_back(empty ? nan : g.model.in_cell);
    c[1].x.push_back(g.level);
    c[1].y.push_back(empty ? nan : g.centroid.in_cell);
    err.x_ticks.push_back(g.level);
    cell.x_ticks.push_back(g.level);
  }
  for (auto& series : s) err.series.push_back(series);
  for (auto& series : c) cell.series.push_back(series);
  return {{"position.json", Dump(j)},
          {"position.csv", csv.str()},
          Png("position_error.png", DrawLinePlot(err)),
          Png("position_in_cell.png", DrawLinePlot(cell))};
}

std::vector<ReportFile> TableCalibrationFiles(const TableCalibrationReport& r,
                                              const Provenance& provenance, std::size_t top_cells) {
  json j;
  j["report"] = "tables";
  j["provenance"] = ProvenanceJson(provenance);
  j["type_names"] = r.type_names;
  j["samples"] = r.samples;
  j["log_likelihood"] = {{"table", r.table_log_likelihood},
                         {"add_one", r.add_one_log_likelihood},
                         {"difference", r.table_log_likelihood - r.add_one_log_likelihood},
                         {"add_one_source", r.add_one_source},
                         {"unit", "nats per cluster, E_q[log p(t')]"}};
  j["expected_calibration_error"] = r.reliability.expected_calibration_error;
  for (const ReliabilityBin& b : r.reliability.bins) {
    j["reliability"].push_back({{"lower", b.lower},
                                {"upper", b.upper},
                                {"mean_predicted", b.mean_predicted},
                                {"mean_observed", b.mean_observed},
                                {"pairs", b.pairs}});
  }
  j["disagreement"] = json::array();
  for (std::size_t i = 0; i < r.disagreement.size() && i < top_cells; ++i) {
    const CellDisagreement& c = r.disagreement[i];
    j["disagreement"].push_back({{"type", r.type_names[c.true_type]},
                                 {"theta_level", c.theta_level},
                                 {"occlusion_level", c.occlusion_level},
                                 {"test_samples", c.test_samples},
                                 {"table_count", c.table_count},
                                 {"kl", c.kl},
                                 {"total_variation", c.total_variation},
                                 {"score", c.score},
                                 {"table_row", c.table_row},
                                 {"observed_row", c.observed_row}});
  }
  j["disagreement_cells"] = r.disagreement.size();
  std::ostringstream rel, dis;
  rel << "lower,upper,mean_predicted,mean_observed,pairs\n";
  ReliabilitySpec spec;
  spec.title = "Reliability of the table on held-out clusters";
  for (const ReliabilityBin& b : r.reliability.bins) {
    rel << CsvNumber(b.lower) << ',' << CsvNumber(b.upper) << ',' << CsvNumber(b.mean_predicted)
        << ',' << CsvNumber(b.mean_observed) << ',' << b.pairs << '\n';
    spec.lower.push_back(b.lower);
    spec.upper.push_back(b.upper);
    spec.mean_predicted.push_back(b.mean_predicted);
    spec.mean_observed.push_back(b.mean_observed);
    spec.counts.push_back(b.pairs);
  }
  dis << "rank,type,theta_level,occlusion_level,test_samples,table_count,kl,total_variation,score";
  for (const std::string& name : r.type_names) dis << ",table_" << name;
  for (const std::string& name : r.type_names) dis << ",observed_" << name;
  dis << '\n';
  for (std::size_t i = 0; i < r.disagreement.size(); ++i) {
    const CellDisagreement& c = r.disagreement[i];
    dis << i + 1 << ',' << r.type_names[c.true_type] << ',' << c.theta_level << ','
        << c.occlusion_level << ',' << c.test_samples << ',' << c.table_count << ','
        << CsvNumber(c.kl) << ',' << CsvNumber(c.total_variation) << ',' << CsvNumber(c.score);
    for (double v : c.table_row) dis << ',' << CsvNumber(v);
    for (double v : c.observed_row) dis << ',' << CsvNumber(v);
    dis << '\n';
  }
  std::vector<ReportFile> files = {{"tables.json", Dump(j)},
                                   {"reliability.csv", rel.str()},
                                   {"disagreement.csv", dis.str()},
                                   Png("reliability.png", DrawReliability(spec))};
  if (!r.disagreement.empty()) {
    BarChartSpec bars;
    bars.title = "Cells where table and test data disagree most";
    bars.y_label = "test samples x KL(observed || table), nats";
    bars.series = {"score"};
    bars.values.emplace_back();
    const std::size_t shown = std::min<std::size_t>(12, r.disagreement.size());
    for (std::size_t i = 0; i < shown; ++i) {
      const CellDisagreement& c = r.disagreement[i];
      bars.categories.push_back(std::to_string(c.true_type) + "/" + std::to_string(c.theta_level) +
                                "/" + std::to_string(c.occlusion_level));
      bars.values[0].push_back(c.score);
    }
    bars.title += " (type/theta/occl)";
    for (std::size_t t = 0; t < r.type_names.size(); ++t) {
      bars.note += (t == 0 ? "types: " : ", ") + std::to_string(t) + " " + r.type_names[t];
    }
    files.push_back(Png("disagreement.png", DrawBarChart(bars)));
  }
  return files;
}

}  // namespace actsee::evaluate
