// The posterior's calibration in the loop: records from episode traces,
// reliability bins, declaration accuracy by threshold, and their files.
#include "evaluate/posterior_calibration.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/rewards.h"
#include "evaluate/plot.h"

namespace actsee::evaluate {
namespace {

void CheckProbability(double p, const char* what, std::size_t index) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw InputError(std::string("posterior calibration: ") + what + "[" + std::to_string(index) +
                     "].p = " + SixDigits(p) + ", expected a probability in [0, 1]");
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

int BinOf(double p, int n) { return std::min(n - 1, static_cast<int>(p * n)); }  // P = 1: the last

// The views groups: pairs at 0, 1, 2 and 3 or more fused views.
constexpr int kViewsGroups = 4;
const char* const kViewsGroupNames[kViewsGroups] = {"0", "1", "2", "3+"};
int GroupOf(const PosteriorPair& pair) { return std::min(pair.views, kViewsGroups - 1); }

using ObjectKey = std::pair<long long, int>;  // (run, object)

// The n bins of the pairs whose views group is `group` (-1: every pair):
// pairs, runs and the pair figures, and the objects, each (run, object)
// once per bin by its first pair there, and their figures.
std::vector<PosteriorBin> BinPairs(const std::vector<PosteriorPair>& pairs, int n, int group) {
  std::vector<PosteriorBin> bins(n);
  std::vector<long long> hits(n, 0), object_hits(n, 0);
  std::vector<double> sum_p(n, 0.0), object_sum_p(n, 0.0);
  std::vector<std::set<long long>> runs(n);
  std::vector<std::set<ObjectKey>> objects(n);
  for (int b = 0; b < n; ++b) {
    bins[b].lower = static_cast<double>(b) / n;
    bins[b].upper = static_cast<double>(b + 1) / n;
  }
  for (const PosteriorPair& pair : pairs) {
    if (group >= 0 && GroupOf(pair) != group) continue;
    const int b = BinOf(pair.p, n);
    ++bins[b].pairs;
    runs[b].insert(pair.run);
    hits[b] += pair.target ? 1 : 0;
    sum_p[b] += pair.p;
    if (objects[b].insert({pair.run, pair.object}).second) {
      object_hits[b] += pair.target ? 1 : 0;
      object_sum_p[b] += pair.p;
    }
  }
  for (int b = 0; b < n; ++b) {
    PosteriorBin& bin = bins[b];
    bin.runs = static_cast<long long>(runs[b].size());
    bin.objects = static_cast<long long>(objects[b].size());
    if (bin.pairs == 0) continue;
    bin.mean_p = sum_p[b] / bin.pairs;
    bin.frequency = static_cast<double>(hits[b]) / bin.pairs;
    bin.interval = WilsonInterval(hits[b], bin.pairs);
    bin.object_mean_p = object_sum_p[b] / bin.objects;
    bin.object_frequency = static_cast<double>(object_hits[b]) / bin.objects;
    bin.object_interval = WilsonInterval(object_hits[b], bin.objects);
  }
  return bins;
}

// The group's top row: the pairs in bins whose lower edge is >= top_p, each
// (run, object) once by its first pair there.
PosteriorTopRow TopRow(const std::vector<PosteriorPair>& pairs, int n, double top_p, int group) {
  PosteriorTopRow row;
  row.views = kViewsGroupNames[group];
  row.min_p = top_p;
  std::set<ObjectKey> seen;
  long long hits = 0;
  double sum_p = 0.0;
  for (const PosteriorPair& pair : pairs) {
    if (GroupOf(pair) != group || static_cast<double>(BinOf(pair.p, n)) / n < top_p) continue;
    if (!seen.insert({pair.run, pair.object}).second) continue;
    ++row.objects;
    hits += pair.target ? 1 : 0;
    sum_p += pair.p;
    row.expected_wrong += 1.0 - pair.p;
  }
  row.wrong = row.objects - hits;
  row.interval = WilsonInterval(hits, row.objects);
  if (row.objects == 0) {
    row.verdict = "no objects";
    return row;
  }
  row.mean_p = sum_p / row.objects;
  row.frequency = static_cast<double>(hits) / row.objects;
  row.verdict = row.interval.upper < row.mean_p   ? "overconfident"
                : row.interval.lower > row.mean_p ? "underconfident"
                                                  : "consistent";
  return row;
}

// The views of each object the belief has fused, after `look`: kFused and
// kFusedAgain multiplied the reading in; seen_view, view_full, memory_full,
// not_in_doubt, no_reading, impossible and off_shelf left the belief as it
// was.
void AddFusedViews(const planner::LookRecord& look,
                   std::vector<std::set<planner::ViewKey>>* views) {
  for (std::size_t o = 0; o < look.outcomes.size() && o < look.view_keys.size(); ++o) {
    const planner::LookOutcome outcome = look.outcomes[o];
    if (outcome != planner::LookOutcome::kFused && outcome != planner::LookOutcome::kFusedAgain)
      continue;
    if (views->size() <= o) views->resize(o + 1);
    (*views)[o].insert(look.view_keys[o]);
  }
}

constexpr const char* kObjectColumns =
    "objects,object_mean_p,object_frequency,object_ci_lower,object_ci_upper";

std::string ObjectCells(const PosteriorBin& b) {
  return std::to_string(b.objects) + ',' + SixDigits(b.object_mean_p) + ',' +
         SixDigits(b.object_frequency) + ',' + SixDigits(b.object_interval.lower) + ',' +
         SixDigits(b.object_interval.upper);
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
             SixDigits(thresholds[t]);
      return false;
    }
  }
  if (!(top_p >= 0.0 && top_p <= 1.0)) {
    *why = "top_p: expected a probability in [0, 1], got " + SixDigits(top_p);
    return false;
  }
  return true;
}

void AddEpisode(const planner::ObjectSearchModel& model, const planner::EpisodeResult& episode,
                PosteriorRecords* records) {
  const int target = model.target_type();
  const int target_class = model.ShapeClass(target);
  std::vector<std::set<planner::ViewKey>> views;  // per object, fused so far
  AddFusedViews(episode.first_look, &views);
  for (const planner::TraceStep& step : episode.trace) {
    const planner::SearchState& world = step.world_before;
    for (int o = 0; o < world.num_objects && o < static_cast<int>(step.p_target_before.size());
         ++o) {
      const planner::TrackedObject& t = world.objects[o];
      if (!t.present || model.ShapeClass(t.type) != target_class) continue;
      const int fused = o < static_cast<int>(views.size()) ? static_cast<int>(views[o].size()) : 0;
      records->pairs.push_back({step.p_target_before[o], t.type == target, 0, o, fused});
    }
    AddFusedViews(step.look, &views);
    const planner::SearchAction& a = step.action;
    if (a.kind == planner::ActionKind::kDeclareFind && a.object >= 0 &&
        a.object < static_cast<int>(step.p_target_before.size())) {
      records->declarations.push_back(
          {false, step.p_target_before[a.object], model.IsRightFind(world, a)});
    } else if (a.kind == planner::ActionKind::kDeclareNone) {
      double none = 1.0;
      for (double p : step.p_target_before) none *= 1.0 - p;
      records->declarations.push_back({true, none, !model.HasTarget(world)});
    }
  }
}

PosteriorCalibration ComputePosteriorCalibration(const PosteriorRecords& records,
                                                 const PosteriorCalibrationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("posterior calibration options: " + why);
  for (std::size_t i = 0; i < records.pairs.size(); ++i) {
    CheckProbability(records.pairs[i].p, "pairs", i);
    if (records.pairs[i].object < 0 || records.pairs[i].views < 0) {
      throw InputError("posterior calibration: pairs[" + std::to_string(i) +
                       "]: object and views must be >= 0, got " +
                       std::to_string(records.pairs[i].object) + " and " +
                       std::to_string(records.pairs[i].views));
    }
  }
  for (std::size_t i = 0; i < records.declarations.size(); ++i) {
    CheckProbability(records.declarations[i].p, "declarations", i);
  }
  PosteriorCalibration c;
  const int n = options.bins;
  c.bins = BinPairs(records.pairs, n, -1);
  for (const PosteriorPair& pair : records.pairs) {
    const double miss = pair.p - (pair.target ? 1.0 : 0.0);
    c.brier += miss * miss;
  }
  c.pairs = static_cast<long long>(records.pairs.size());
  if (c.pairs > 0) c.brier /= static_cast<double>(c.pairs);
  for (const PosteriorBin& bin : c.bins) {
    if (bin.pairs == 0) continue;
    c.ece += static_cast<double>(bin.pairs) / c.pairs * std::abs(bin.mean_p - bin.frequency);
  }
  for (int g = 0; g < kViewsGroups; ++g) {
    c.by_views.push_back({kViewsGroupNames[g], BinPairs(records.pairs, n, g)});
    c.top.push_back(TopRow(records.pairs, n, options.top_p, g));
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
         "lower,frequency_ci_upper,"
      << kObjectColumns << '\n';
  for (const PlannerCalibration& pc : c) {
    for (const PosteriorBin& b : pc.calibration.bins) {
      out << pc.planner << ',' << SixDigits(b.lower) << ',' << SixDigits(b.upper) << ',' << b.pairs
          << ',' << b.runs << ',' << SixDigits(b.mean_p) << ',' << SixDigits(b.frequency) << ','
          << SixDigits(b.interval.lower) << ',' << SixDigits(b.interval.upper) << ','
          << ObjectCells(b) << '\n';
    }
  }
  return out.str();
}

std::string PosteriorReliabilityByViewsCsv(const std::vector<PlannerCalibration>& c) {
  std::ostringstream out;
  out << "planner,views,bin_lower,bin_upper,pairs,runs," << kObjectColumns << '\n';
  for (const PlannerCalibration& pc : c) {
    for (const PosteriorViewsGroup& g : pc.calibration.by_views) {
      for (const PosteriorBin& b : g.bins) {
        out << pc.planner << ',' << g.views << ',' << SixDigits(b.lower) << ','
            << SixDigits(b.upper) << ',' << b.pairs << ',' << b.runs << ',' << ObjectCells(b)
            << '\n';
      }
    }
  }
  return out.str();
}

std::string PosteriorTopByViewsCsv(const std::vector<PlannerCalibration>& c) {
  std::ostringstream out;
  out << "planner,views,min_p,objects,wrong,expected_wrong,object_mean_p,object_frequency,"
         "object_ci_lower,object_ci_upper,verdict\n";
  for (const PlannerCalibration& pc : c) {
    for (const PosteriorTopRow& t : pc.calibration.top) {
      out << pc.planner << ',' << t.views << ',' << SixDigits(t.min_p) << ',' << t.objects << ','
          << t.wrong << ',' << SixDigits(t.expected_wrong) << ',' << SixDigits(t.mean_p) << ','
          << SixDigits(t.frequency) << ',' << SixDigits(t.interval.lower) << ','
          << SixDigits(t.interval.upper) << ',' << t.verdict << '\n';
    }
  }
  return out.str();
}

std::string PosteriorTopMarkdown(const std::vector<PlannerCalibration>& c) {
  if (c.empty() || c.front().calibration.top.empty()) return "";
  std::ostringstream md;
  md << "\n## Posterior at P >= " << SixDigits(c.front().calibration.top.front().min_p)
     << ", per object, by views fused\n\n"
     << "| planner | views | objects | wrong | expected wrong | mean P | frequency [Wilson 95%] | "
        "verdict |\n|---|---|---|---|---|---|---|---|\n";
  for (const PlannerCalibration& pc : c) {
    for (const PosteriorTopRow& t : pc.calibration.top) {
      const std::string figures =
          t.objects == 0
              ? "- | - | -"
              : fmt::format("{:.2f} | {:.4f} | {:.4f} [{:.4f}, {:.4f}]", t.expected_wrong, t.mean_p,
                            t.frequency, t.interval.lower, t.interval.upper);
      md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", pc.planner, t.views, t.objects,
                        t.wrong, figures, t.verdict);
    }
  }
  md << "\nEach (run, object) once, by its first pair in the bins at P >= "
     << SixDigits(c.front().calibration.top.front().min_p)
     << "; views: the distinct views of the object the belief had fused when the planner acted. "
        "Expected wrong: the sum of 1 - P over them. Per bin: "
        "posterior_reliability_by_views.csv.\n";
  return md.str();
}

std::string PosteriorDeclarationsCsv(const std::vector<PlannerCalibration>& c) {
  std::ostringstream out;
  out << "planner,min_p,kind,declarations,right,right_rate,rate_ci_lower,rate_ci_upper\n";
  for (const PlannerCalibration& pc : c) {
    for (const DeclarationRow& d : pc.calibration.declarations) {
      out << pc.planner << ',' << SixDigits(d.threshold) << ',' << d.kind << ',' << d.declarations
          << ',' << d.right << ',' << SixDigits(d.rate) << ',' << SixDigits(d.interval.lower) << ','
          << SixDigits(d.interval.upper) << '\n';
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
          {"posterior_reliability.png", std::string(png.begin(), png.end())},
          {"posterior_reliability_by_views.csv", PosteriorReliabilityByViewsCsv(c)},
          {"posterior_top_by_views.csv", PosteriorTopByViewsCsv(c)}};
}

}  // namespace actsee::evaluate
