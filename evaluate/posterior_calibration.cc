// The posterior's calibration in the loop: records from episode traces,
// reliability bins, declaration accuracy by threshold, and their files.
#include "evaluate/posterior_calibration.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/rewards.h"
#include "evaluate/plot.h"

namespace actsee::evaluate {
namespace {

std::string Number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

void CheckProbability(double p, const char* what, std::size_t index) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw InputError(std::string("posterior calibration: ") + what + "[" + std::to_string(index) +
                     "].p = " + Number(p) + ", expected a probability in [0, 1]");
  }
}

DeclarationRow CountDeclarations(const std::vector<DeclarationRecord>& records, double threshold,
                                 const std::string& kind) {
  DeclarationRow row;
  row.threshold = threshold;
  row.kind = kind;
  for (const DeclarationRecord& d : records) {
    if (d.p < threshold || (kind == "find" && d.none) || (kind == "none" && !d.none)) continue;
    ++row.declarations;
    row.right += d.correct ? 1 : 0;
  }
  row.rate = row.declarations > 0 ? static_cast<double>(row.right) / row.declarations : 0.0;
  row.interval = WilsonInterval(row.right, row.declarations);
  return row;
}

}  // namespace

bool PosteriorCalibrationOptions::IsValid(std::string* why) const {
  if (bins < 1 || bins > 1000) {
    *why = "bins: expected 1 to 1000, got " + std::to_string(bins);
    return false;
  }
  for (std::size_t t = 0; t < thresholds.size(); ++t) {
    if (!(thresholds[t] >= 0.0 && thresholds[t] <= 1.0)) {
      *why = "thresholds[" + std::to_string(t) + "]: expected a probability in [0, 1], got " +
             Number(thresholds[t]);
      return false;
    }
  }
  return true;
}

void AddEpisode(const planner::ObjectSearchModel& model, const planner::EpisodeResult& episode,
                PosteriorRecords* records) {
  const int target = model.target_type();
  const int target_class = model.ShapeClass(target);
  for (const planner::TraceStep& step : episode.trace) {
    const planner::SearchState& world = step.world_before;
    for (int o = 0; o < world.num_objects && o < static_cast<int>(step.p_target_before.size());
         ++o) {
      const planner::TrackedObject& t = world.objects[o];
      if (!t.present || model.ShapeClass(t.type) != target_class) continue;
      records->pairs.push_back({step.p_target_before[o], t.type == target});
    }
    const planner::SearchAction& a = step.action;
    if (a.kind == planner::ActionKind::kDeclareFind && a.object >= 0 &&
        a.object < static_cast<int>(step.p_target_before.size())) {
      records->declarations.push_back(
          {false, step.p_target_before[a.object], step.reward == core::kRewardFindCorrect});
    } else if (a.kind == planner::ActionKind::kDeclareNone) {
      double none = 1.0;
      for (double p : step.p_target_before) none *= 1.0 - p;
      records->declarations.push_back({true, none, step.reward == core::kRewardNoneCorrect});
    }
  }
}

PosteriorCalibration ComputePosteriorCalibration(const PosteriorRecords& records,
                                                 const PosteriorCalibrationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("posterior calibration options: " + why);
  for (std::size_t i = 0; i < records.pairs.size(); ++i)
    CheckProbability(records.pairs[i].p, "pairs", i);
  for (std::size_t i = 0; i < records.declarations.size(); ++i) {
    CheckProbability(records.declarations[i].p, "declarations", i);
  }
  PosteriorCalibration c;
  const int n = options.bins;
  c.bins.resize(n);
  std::vector<long long> hits(n, 0);
  std::vector<double> sum_p(n, 0.0);
  std::vector<std::set<long long>> runs(n);
  for (int b = 0; b < n; ++b) {
    c.bins[b].lower = static_cast<double>(b) / n;
    c.bins[b].upper = static_cast<double>(b + 1) / n;
  }
  for (const PosteriorPair& pair : records.pairs) {
    const int b = std::min(n - 1, static_cast<int>(pair.p * n));  // P = 1 in the last bin
    ++c.bins[b].pairs;
    runs[b].insert(pair.run);
    hits[b] += pair.target ? 1 : 0;
    sum_p[b] += pair.p;
    const double miss = pair.p - (pair.target ? 1.0 : 0.0);
    c.brier += miss * miss;
  }
  c.pairs = static_cast<long long>(records.pairs.size());
  if (c.pairs > 0) c.brier /= static_cast<double>(c.pairs);
  for (int b = 0; b < n; ++b) {
    PosteriorBin& bin = c.bins[b];
    bin.runs = static_cast<long long>(runs[b].size());
    if (bin.pairs == 0) continue;
    bin.mean_p = sum_p[b] / bin.pairs;
    bin.frequency = static_cast<double>(hits[b]) / bin.pairs;
    bin.interval = WilsonInterval(hits[b], bin.pairs);
    c.ece += static_cast<double>(bin.pairs) / c.pairs * std::abs(bin.mean_p - bin.frequency);
  }
  for (double threshold : options.thresholds) {
    for (const char* kind : {"find", "none", "all"}) {
      c.declarations.push_back(CountDeclarations(records.declarations, threshold, kind));
    }
  }
  return c;
}

std::vector<PlannerCalibration> ComputePlannerCalibrations(
    const std::vector<std::string>& planners, const std::vector<PlannerRun>& runs,
    const PosteriorCalibrationOptions& options) {
  std::vector<PosteriorRecords> of(planners.size() + 1);  // per planner, then all
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const PlannerRun& run = runs[r];
    if (run.planner >= planners.size()) {
      throw InputError("posterior calibration: runs[" + std::to_string(r) +
                       "].planner = " + std::to_string(run.planner) + ", expected one of the " +
                       std::to_string(planners.size()) + " planners");
    }
    for (PosteriorRecords* into : {&of[run.planner], &of.back()}) {
      for (PosteriorPair pair : run.records.pairs) {
        pair.run = static_cast<long long>(r);
        into->pairs.push_back(pair);
      }
      into->declarations.insert(into->declarations.end(), run.records.declarations.begin(),
                                run.records.declarations.end());
    }
  }
  // "all" first, so that a bad record is named by its index among all of them.
  const PosteriorCalibration all = ComputePosteriorCalibration(of.back(), options);
  std::vector<PlannerCalibration> out;
  for (std::size_t p = 0; p < planners.size(); ++p)
    out.push_back({planners[p], ComputePosteriorCalibration(of[p], options)});
  out.push_back({"all", all});
  return out;
}

std::string PosteriorReliabilityCsv(const std::vector<PlannerCalibration>& c) {
  std::ostringstream out;
  out << "planner,bin_lower,bin_upper,pairs,runs,mean_p_target,target_frequency,frequency_ci_"
         "lower,frequency_ci_upper\n";
  for (const PlannerCalibration& pc : c) {
    for (const PosteriorBin& b : pc.calibration.bins) {
      out << pc.planner << ',' << Number(b.lower) << ',' << Number(b.upper) << ',' << b.pairs << ','
          << b.runs << ',' << Number(b.mean_p) << ',' << Number(b.frequency) << ','
          << Number(b.interval.lower) << ',' << Number(b.interval.upper) << '\n';
    }
  }
  return out.str();
}

std::string PosteriorDeclarationsCsv(const std::vector<PlannerCalibration>& c) {
  std::ostringstream out;
  out << "planner,min_p,kind,declarations,right,right_rate,rate_ci_lower,rate_ci_upper\n";
  for (const PlannerCalibration& pc : c) {
    for (const DeclarationRow& d : pc.calibration.declarations) {
      out << pc.planner << ',' << Number(d.threshold) << ',' << d.kind << ',' << d.declarations
          << ',' << d.right << ',' << Number(d.rate) << ',' << Number(d.interval.lower) << ','
          << Number(d.interval.upper) << '\n';
    }
  }
  return out.str();
}

std::vector<ReportFile> PosteriorCalibrationFiles(const std::vector<PlannerCalibration>& c,
                                                  const std::string& title) {
  ReliabilitySpec spec;
  spec.title = title;
  spec.x_label = "P(target) when the planner acted";
  spec.y_label = "fraction that were the target";
  spec.counts_label = "(step, object) pairs per bin, all planners (log scale)";
  for (std::size_t k = 0; k < c.size(); ++k) {
    const PosteriorCalibration& pc = c[k].calibration;
    const bool pooled = k + 1 == c.size();  // the histogram; its curve is the planners' together
    ReliabilitySpec::Curve curve;
    curve.name = c[k].planner;
    for (const PosteriorBin& b : pc.bins) {
      if (pooled) {
        spec.lower.push_back(b.lower);
        spec.upper.push_back(b.upper);
        spec.mean_predicted.push_back(b.mean_p);
        spec.mean_observed.push_back(b.frequency);
        spec.counts.push_back(b.pairs);
      }
      curve.mean_predicted.push_back(b.mean_p);
      curve.mean_observed.push_back(b.frequency);
      curve.counts.push_back(b.pairs);
    }
    if (!pooled) spec.curves.push_back(std::move(curve));
  }
  const std::vector<unsigned char> png = DrawReliability(spec);
  return {{"posterior_reliability.csv", PosteriorReliabilityCsv(c)},
          {"posterior_declarations.csv", PosteriorDeclarationsCsv(c)},
          {"posterior_reliability.png", std::string(png.begin(), png.end())}};
}

}  // namespace actsee::evaluate
