// Calibration of the planner's posterior in the loop: a
// posterior the planner trusts must be right as often as it says. From the
// per-step records of the episode loop: binned P(target) at decision time
// against how often that object was the target (a reliability table and
// diagram), and, for every declaration made at P >= p, how often it was right;
// per planner and pooled ("all"), each bin with how many runs it stands on.
// Pairs of one object at consecutive steps are nearly copies, so each bin
// also counts objects (each (run, object) once, by its first pair in the
// bin), and the object-level figures are split by how many views of the
// object the belief had fused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "evaluate/report_directory.h"
#include "evaluate/stats.h"
#include "planner/episode.h"
#include "planner/object_search.h"

namespace actsee::evaluate {

struct PosteriorCalibrationOptions {
  int bins = 10;  // equal-width bins of P(target) over [0, 1]
  // Declarations are counted at P >= each of these.
  std::vector<double> thresholds{0.5, 0.9, 0.95, 0.99, 0.999};
  // The top bins of the per-views summary (PosteriorTopRow): those whose
  // lower edge is >= this.
  double top_p = 0.9;
  bool IsValid(std::string* why) const;  // names the violated field
};

// One object's P(target) when the policy acted, and whether it was the target.
struct PosteriorPair {
  double p = 0.0;
  bool target = false;
  long long run = 0;  // which run (episode) it came from; a bin counts the distinct ones
  int object = 0;     // the tracked object's index in its run; (run, object) is one object
  // How many distinct views of the object the belief had fused before this
  // decision (AddEpisode: the distinct LookRecord::view_keys over the looks
  // so far, the first look included, whose outcome was kFused or kFusedAgain).
  int views = 0;
};

// One declaration: FIND(i) at P(i), or NONE at P(no target), and whether it
// was right.
struct DeclarationRecord {
  bool none = false;
  double p = 0.0;
  bool correct = false;
};

// What the calibration is computed from; Add* append to it.
struct PosteriorRecords {
  std::vector<PosteriorPair> pairs;
  std::vector<DeclarationRecord> declarations;
};

// The records of one episode's trace (EpisodeOptions::record_trace): per
// step, one pair per object on the shelf whose shape class holds the target
// type (the others are certain not to be it), and the declaration that
// ended the episode, if any. Each pair names its object and the views of it
// fused so far: a look counts where its LookOutcome multiplied the reading
// in (kFused, a fresh view; kFusedAgain, a view fused before, by the look
// model's weight), so a repeat at one view does not raise the count; the
// other outcomes leave the belief as it was. @pre the trace's p_target_before and
// world_before are filled (they are when the trace is recorded).
void AddEpisode(const planner::ObjectSearchModel& model, const planner::EpisodeResult& episode,
                PosteriorRecords* records);

struct PosteriorBin {
  double lower = 0.0, upper = 0.0;
  long long pairs = 0;
  long long runs = 0;      // distinct runs (PosteriorPair::run) among the pairs
  double mean_p = 0.0;     // mean P(target) of the bin's pairs
  double frequency = 0.0;  // fraction of them that were the target
  Interval interval;       // Wilson 95% interval of the frequency
  // Per object: each distinct (run, object) among the pairs is one entry, its
  // first pair in the bin (in record order).
  long long objects = 0;
  double object_mean_p = 0.0;     // mean P(target) of the entries
  double object_frequency = 0.0;  // fraction of them that were the target
  Interval object_interval;       // Wilson 95% interval over the entries
};

// The pairs made at `views` fused views of their object ("0", "1", "2",
// "3+"), binned as PosteriorCalibration::bins (each (run, object) once per
// bin and group).
struct PosteriorViewsGroup {
  std::string views;
  std::vector<PosteriorBin> bins;
};

// One views group over the top bins (lower edge >= top_p): each (run,
// object) once, by its first pair there; wrong entries against the
// expected number, the sum of 1 - P over the entries.
struct PosteriorTopRow {
  std::string views;
  double min_p = 0.0;  // PosteriorCalibrationOptions::top_p
  long long objects = 0;
  long long wrong = 0;  // entries that were not the target
  double expected_wrong = 0.0;
  double mean_p = 0.0, frequency = 0.0;  // of the entries; 0 when there are none
  Interval interval;                     // Wilson 95% of the frequency
  // "overconfident" (the interval is below mean_p), "underconfident" (above
  // it), "consistent" (it holds mean_p) or "no objects".
  std::string verdict;
};

struct DeclarationRow {
  double threshold = 0.0;
  std::string kind;  // "find", "none" or "all"
  long long declarations = 0;
  long long right = 0;
  double rate = 0.0;  // right / declarations; 0 when there are none
  Interval interval;  // Wilson 95%
};

struct PosteriorCalibration {
  std::vector<PosteriorBin> bins;
  std::vector<DeclarationRow> declarations;  // per threshold: find, none, all
  long long pairs = 0;
  double brier = 0.0;  // mean (P - target)^2 over the pairs; 0 when there are none
  // Expected calibration error: sum over bins of pairs / total |mean_p - frequency|.
  double ece = 0.0;
  std::vector<PosteriorViewsGroup> by_views;  // "0", "1", "2", "3+"
  std::vector<PosteriorTopRow> top;           // one per views group, in that order
};

// @throws InputError when the options are invalid or a record's P is not in [0, 1].
PosteriorCalibration ComputePosteriorCalibration(const PosteriorRecords& records,
                                                 const PosteriorCalibrationOptions& options = {});

// One run's records and the planner that ran it (an index into the
// planners of ComputePlannerCalibrations).
struct PlannerRun {
  std::size_t planner = 0;
  PosteriorRecords records;
};

// The calibration of one planner's runs, or of every run ("all").
struct PlannerCalibration {
  std::string planner;
  PosteriorCalibration calibration;
};

// One calibration per planner, in the order of `planners`, then "all" over
// every run. Each is over its runs' records in the order given (so "all" is
// ComputePosteriorCalibration of the records concatenated); pairs are per
// step, and each run is its own PosteriorPair::run (its index in `runs`).
// @throws InputError as ComputePosteriorCalibration, or for a run whose
// planner is not one of `planners`.
std::vector<PlannerCalibration> ComputePlannerCalibrations(
    const std::vector<std::string>& planners, const std::vector<PlannerRun>& runs,
    const PosteriorCalibrationOptions& options = {});

// CSV texts (a header line, then one row per bin, views group and bin, top
// row or declaration row of each calibration, its planner first).
std::string PosteriorReliabilityCsv(const std::vector<PlannerCalibration>& c);
std::string PosteriorReliabilityByViewsCsv(const std::vector<PlannerCalibration>& c);
std::string PosteriorTopByViewsCsv(const std::vector<PlannerCalibration>& c);
std::string PosteriorDeclarationsCsv(const std::vector<PlannerCalibration>& c);
// A Markdown section: the top rows of each calibration, for table1.md.
std::string PosteriorTopMarkdown(const std::vector<PlannerCalibration>& c);

// posterior_reliability.csv, posterior_declarations.csv,
// posterior_reliability.png (its title `title`: one curve per planner, the
// pair counts of the last calibration, "all", below),
// posterior_reliability_by_views.csv and posterior_top_by_views.csv, for a
// report directory.
std::vector<ReportFile> PosteriorCalibrationFiles(const std::vector<PlannerCalibration>& c,
                                                  const std::string& title);

}  // namespace actsee::evaluate
