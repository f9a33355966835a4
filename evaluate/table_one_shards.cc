// Writing and merging Table I shards (JSON; doubles round-trip exactly).
#include "evaluate/table_one_shards.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/fnv1a.h"
#include "core/version.h"
#include "evaluate/despot_settings.h"

namespace actsee::evaluate {
namespace {

using nlohmann::json;

// Whether the table holds confusion groups or weights (format 3.2), which a
// shard then carries: a table without (every group and eps 0) hashes and
// serialises as before they existed, so its shards merge with older ones.
bool HasConfusionData(const planner::ObservationTable& table) {
  for (std::uint8_t g : table.confusion_groups()) {
    if (g != 0) return true;
  }
  return table.has_confusion();
}

// FNV-1a over the table's names, dimensions, cell schemes, probabilities and
// counts, and its confusion groups and weights when it has any.
std::string TableHash(const planner::ObservationTable& table) {
  std::uint64_t h = kFnv1aOffsetBasis;
  for (const std::string& name : table.type_names()) h = Fnv1a64(name.data(), name.size() + 1, h);
  const int dims[4] = {table.num_types(), table.theta_levels(), table.whole_levels(),
                       table.region_levels()};
  h = Fnv1a64(dims, sizeof dims, h);
  for (const core::CellScheme scheme : table.schemes()) {
    const auto byte = static_cast<std::uint8_t>(scheme);
    h = Fnv1a64(&byte, 1, h);
  }
  h = Fnv1a64(table.probabilities().data(), table.probabilities().size() * sizeof(float), h);
  h = Fnv1a64(table.counts().data(), table.counts().size() * sizeof(std::uint32_t), h);
  if (HasConfusionData(table)) {
    h = Fnv1a64(table.confusion_groups().data(), table.confusion_groups().size(), h);
    h = Fnv1a64(table.confusable_weights().data(),
                table.confusable_weights().size() * sizeof(float), h);
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, h);
  return text;
}

json OptionsJson(const TableOneOptions& o) {
  json j = {{"mode", o.mode},
            {"planners", o.planners},
            {"runs", o.runs},
            {"seed", o.seed},
            {"step_cap", o.step_cap},
            {"discount", o.discount},
            {"despot", DespotSettingsJson(planner::EffectiveDespotOptions(o.policy))}};
  // Only when set, so that shards written before the prior existed still
  // merge with shards of the uniform prior.
  if (o.target_prior) j["target_prior"] = *o.target_prior;
  // Likewise only when not the paper's (shards written before them).
  if (o.rewards != core::Rewards::Paper()) j["rewards"] = RewardsJson(o.rewards);
  // Only in perception mode, the one that checks the table in the loop.
  if (o.mode == "perception") j["loop_check"] = LoopCheckJson(o.loop_check);
  return j;
}

TableOneOptions OptionsOf(const json& j) {
  TableOneOptions o;
  o.mode = j.at("mode").get<std::string>();
  o.planners = j.at("planners").get<std::vector<std::string>>();
  o.runs = j.at("runs").get<int>();
  o.seed = j.at("seed").get<std::uint64_t>();
  o.step_cap = j.at("step_cap").get<int>();
  o.discount = j.value("discount", core::kDiscount);  // shards written before it: 0.95
  o.policy = PolicyOptionsOf(j.at("despot"));
  if (j.contains("target_prior")) o.target_prior = j.at("target_prior").get<double>();
  if (j.contains("rewards")) o.rewards = RewardsOfJson(j.at("rewards"));
  if (j.contains("loop_check")) o.loop_check = LoopCheckOptionsOf(j.at("loop_check"));
  return o;
}

// A run's posterior records (perception mode): pairs [p, target, object,
// views] and declarations [none, p, correct], in the order they were made.
json PosteriorJson(const PosteriorRecords& records) {
  json pairs = json::array(), declarations = json::array();
  for (const PosteriorPair& pair : records.pairs)
    pairs.push_back({pair.p, pair.target, pair.object, pair.views});
  for (const DeclarationRecord& d : records.declarations)
    declarations.push_back({d.none, d.p, d.correct});
  return {{"pairs", pairs}, {"declarations", declarations}};
}

PosteriorRecords PosteriorOf(const json& j, const std::string& where) {
  const InputError bad(where +
                       ": posterior: expected pairs [p, target, object, views] and declarations "
                       "[none, p, correct]");
  if (!j.is_object() || !j.contains("pairs") || !j.contains("declarations")) throw bad;
  PosteriorRecords records;
  try {
    const json& pairs = j.at("pairs");
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const json& pair = pairs.at(k);
      // A count: an integer in [0, 2^31); a shard written before pairs named
      // their object and views holds [p, target].
      const auto count = [&pair](std::size_t i) {
        return pair.at(i).is_number_integer() && pair.at(i).get<long long>() >= 0 &&
               pair.at(i).get<long long>() <= 2147483647LL;
      };
      if (!pair.is_array() || pair.size() != 4 || !count(2) || !count(3)) {
        throw InputError(where + ": posterior: pairs[" + std::to_string(k) +
                         "]: expected [p, target, object, views] (object and views: integers >= "
                         "0; a shard of an older actsee lacks them: rerun it)");
      }
      records.pairs.push_back({pair.at(0).get<double>(), pair.at(1).get<bool>(), 0,
                               pair.at(2).get<int>(), pair.at(3).get<int>()});
    }
    for (const json& d : j.at("declarations")) {
      if (!d.is_array() || d.size() != 3) throw bad;
      records.declarations.push_back(
          {d.at(0).get<bool>(), d.at(1).get<double>(), d.at(2).get<bool>()});
    }
  } catch (const json::exception&) {
    throw bad;
  }
  return records;
}

// A run's first looks (perception mode): [look, object, table_type, theta,
// cell, [x...]] each, in the order they were made.
json LoopLooksJson(const std::vector<LoopLook>& looks) {
  json out = json::array();
  for (const LoopLook& l : looks)
    out.push_back({l.look, l.object, l.table_type, l.theta, l.cell, l.x});
  return out;
}

std::vector<LoopLook> LoopLooksOf(const json& j, const std::string& where) {
  const InputError bad(where +
                       ": loop_looks: expected [look, object, table_type, theta, cell, [x...]]");
  if (!j.is_array()) throw bad;
  std::vector<LoopLook> looks;
  try {
    for (const json& l : j) {
      if (!l.is_array() || l.size() != 6 || !l.at(5).is_array()) throw bad;
      looks.push_back({l.at(0).get<int>(), l.at(1).get<int>(), l.at(2).get<int>(),
                       l.at(3).get<int>(), l.at(4).get<int>(), l.at(5).get<std::vector<double>>()});
    }
  } catch (const json::exception&) {
    throw bad;
  }
  return looks;
}

// The table's content in a perception shard's settings, so that the merge
// can check the first looks against it (its rows are what the loop table
// check compares with): what TableHash covers, and the rows' concentrations;
// the confusion groups and weights only when the table has any, so that
// the shards of a table without stay as they were (read back as none).
json TableContentJson(const planner::ObservationTable& table) {
  json schemes = json::array();
  for (const core::CellScheme scheme : table.schemes()) schemes.push_back(static_cast<int>(scheme));
  json j = {{"types", table.type_names()},
            {"schemes", schemes},
            {"theta_levels", table.theta_levels()},
            {"whole_levels", table.whole_levels()},
            {"region_levels", table.region_levels()},
            {"probabilities", table.probabilities()},
            {"counts", table.counts()},
            {"concentrations", table.concentrations()}};
  if (HasConfusionData(table)) {
    j["confusion_groups"] = table.confusion_groups();
    j["confusable_weights"] = table.confusable_weights();
  }
  return j;
}

// The table of a perception shard's settings.loop_table, checked against
// settings.table_hash.
planner::ObservationTable TableContentOf(const json& settings, const std::string& path) {
  if (!settings.contains("loop_table")) {
    throw InputError(path +
                     ": settings.loop_table: missing (a perception shard holds the table's rows)");
  }
  const json& j = settings.at("loop_table");
  try {
    std::vector<core::CellScheme> schemes;
    for (const json& s : j.at("schemes")) {
      const int v = s.get<int>();
      if (v != 0 && v != 1)
        throw InputError(path + ": settings.loop_table.schemes: expected 0 or 1");
      schemes.push_back(static_cast<core::CellScheme>(v));
    }
    planner::ObservationTable table(
        j.at("types").get<std::vector<std::string>>(), schemes, j.at("theta_levels").get<int>(),
        j.at("whole_levels").get<int>(), j.at("region_levels").get<int>());
    const auto p = j.at("probabilities").get<std::vector<float>>();
    const auto counts = j.at("counts").get<std::vector<std::uint32_t>>();
    const auto a = j.at("concentrations").get<std::vector<float>>();
    const std::size_t k = static_cast<std::size_t>(table.row_size());
    if (p.size() != table.num_rows() * k || counts.size() != table.num_rows() ||
        a.size() != table.num_rows()) {
      throw InputError(path +
                       ": settings.loop_table: probabilities, counts or concentrations of the "
                       "wrong size");
    }
    std::size_t row = 0;
    for (int t = 0; t < table.num_types(); ++t) {
      for (int theta = 0; theta < table.theta_levels(); ++theta) {
        for (int c = 0; c < table.cells(t); ++c, ++row) {
          table.SetRow(t, theta, c,
                       std::vector<float>(p.begin() + row * k, p.begin() + (row + 1) * k));
          table.SetCount(t, theta, c, counts[row]);
          table.SetConcentration(t, theta, c, a[row]);
        }
      }
    }
    if (j.contains("confusion_groups") || j.contains("confusable_weights")) {
      table.SetConfusion(j.at("confusion_groups").get<std::vector<std::uint8_t>>(),
                         j.at("confusable_weights").get<std::vector<float>>());
    }
    if (TableHash(table) != settings.at("table_hash").get<std::string>())
      throw InputError(path + ": settings.loop_table: does not match settings.table_hash");
    return table;
  } catch (const json::exception& e) {
    throw InputError(path + ": settings.loop_table: " + e.what());
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw InputError(path + ": settings.loop_table: " + what);
  }
}

json RecordJson(std::size_t planner, const RunRecord& r, bool posterior) {
  json counts = json::array();
  for (const auto& [name, value] : r.source_counts) counts.push_back({name, value});
  json j = {{"planner", planner},
            {"run", r.run},
            {"seed", r.seed},
            {"reward", r.reward},
            {"success", r.success()},
            {"end", planner::EpisodeEndName(r.end)},
            {"steps", r.steps},
            {"step_cap_hit", r.step_cap_hit()},
            {"memory_full_steps", r.memory_full_steps},
            {"planning_ms", r.planning_ms},
            {"search_status_steps", r.search_status_steps},
            {"source_counts", counts}};
  // Only in perception mode, so that other shards stay as they were.
  if (posterior) {
    j["posterior"] = PosteriorJson(r.posterior);
    j["loop_looks"] = LoopLooksJson(r.loop_looks);
  }
  return j;
}

// `where` ("shard.json: case1") names the record in a refusal; `posterior`:
// the record must hold its posterior records (perception mode).
RunRecord RecordOf(const json& j, const std::string& where, bool posterior) {
  RunRecord r;
  r.run = j.at("run").get<int>();
  const std::string end =
      j.contains("end") && j.at("end").is_string() ? j.at("end").get<std::string>() : "";
  const std::optional<planner::EpisodeEnd> parsed = planner::EpisodeEndOf(end);
  if (!parsed) {
    std::string names;
    for (int k = 0; k < planner::kEpisodeEndCount; ++k)
      names += (k ? ", " : "") +
               std::string(planner::EpisodeEndName(static_cast<planner::EpisodeEnd>(k)));
    throw InputError(where + ": run " + std::to_string(r.run) + ": end: expected one of " + names +
                     ", got '" + end + "'");
  }
  r.end = *parsed;
  r.seed = j.at("seed").get<std::uint64_t>();
  r.reward = j.at("reward").get<double>();
  r.steps = j.at("steps").get<int>();
  // The file's two flags say the end again (RecordJson writes them from it);
  // the record keeps only the end, and a shard whose flags disagree with it is
  // spoiled, not read either way.
  if (j.at("success").get<bool>() != r.success() ||
      j.at("step_cap_hit").get<bool>() != r.step_cap_hit()) {
    throw InputError(where + ": run " + std::to_string(r.run) + ": end '" + end +
                     "' disagrees with success/step_cap_hit");
  }
  r.memory_full_steps = j.at("memory_full_steps").get<int>();
  r.planning_ms = j.at("planning_ms").get<double>();
  r.search_status_steps = j.at("search_status_steps").get<planner::SearchStatusCounts>();
  for (const json& c : j.at("source_counts")) {
    r.source_counts.emplace_back(c.at(0).get<std::string>(), c.at(1).get<long long>());
  }
  if (posterior) {
    const std::string run = where + ": run " + std::to_string(r.run);
    if (!j.contains("posterior"))
      throw InputError(run + ": posterior: missing (a perception shard holds each run's records)");
    r.posterior = PosteriorOf(j.at("posterior"), run);
    if (!j.contains("loop_looks"))
      throw InputError(run + ": loop_looks: missing (a perception shard holds each run's looks)");
    r.loop_looks = LoopLooksOf(j.at("loop_looks"), run);
  }
  return r;
}

// The first key (a path "a.b") where two settings objects differ.
std::string FirstDifference(const json& a, const json& b, const std::string& prefix) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      if (!b.contains(key)) return path;
      if (value != b.at(key)) return FirstDifference(value, b.at(key), path);
    }
    for (const auto& [key, value] : b.items()) {
      if (!a.contains(key)) return prefix.empty() ? key : prefix + "." + key;
    }
  }
  return prefix.empty() ? "settings" : prefix;
}

struct ShardFile {
  std::string path, dir;
  int index = 0, count = 0;
  json doc;
};

ShardFile ReadShard(const std::string& dir) {
  ShardFile f;
  f.dir = dir;
  f.path = (std::filesystem::path(dir) / "shard.json").string();
  std::ifstream in(f.path);
  if (!in)
    throw InputError(f.path + ": cannot be read (not the output of actsee benchmark --shard?)");
  try {
    f.doc = json::parse(in);
    if (f.doc.at("report").get<std::string>() != "table1-shard") {
      throw InputError(f.path + ": report: expected table1-shard");
    }
    f.index = f.doc.at("shard").at("index").get<int>();
    f.count = f.doc.at("shard").at("count").get<int>();
    (void)f.doc.at("settings").at("options");
  } catch (const json::exception& e) {
    throw InputError(f.path + ": not a benchmark shard (" + e.what() + ")");
  }
  if (f.count < 1 || f.index < 0 || f.index >= f.count) {
    throw InputError(f.path + ": shard: expected 0 <= index < count, got " +
                     std::to_string(f.index) + "/" + std::to_string(f.count));
  }
  return f;
}

// Refuses a set of shards that is not one run's N shards, each once: another
// N, other settings, a repeated or a missing shard.
void CheckShardSet(const std::vector<ShardFile>& shards) {
  const ShardFile& first = shards.front();
  std::map<int, std::string> seen;
  for (const ShardFile& f : shards) {
    if (f.count != first.count) {
      throw InputError(f.path + ": shard " + std::to_string(f.index) + "/" +
                       std::to_string(f.count) + " is of a run in " + std::to_string(f.count) +
                       " shards, " + first.path + " of " + std::to_string(first.count));
    }
    if (f.doc.at("settings") != first.doc.at("settings")) {
      throw InputError(f.path + ": settings differ from " + first.path + " (" +
                       FirstDifference(first.doc.at("settings"), f.doc.at("settings"), "") + ")");
    }
    const auto [it, fresh] = seen.emplace(f.index, f.path);
    if (!fresh) {
      throw InputError(f.path + ": shard " + std::to_string(f.index) + "/" +
                       std::to_string(f.count) + " given twice (also " + it->second + ")");
    }
  }
  for (int k = 0; k < first.count; ++k) {
    if (!seen.count(k)) {
      throw InputError("benchmark merge: shard " + std::to_string(k) + "/" +
                       std::to_string(first.count) + " is missing (given: " +
                       std::to_string(shards.size()) + " of " + std::to_string(first.count) + ")");
    }
  }
}

std::vector<ReportFile> PicturesOf(const std::string& dir) {
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("pictures_", 0) == 0 && entry.path().extension() == ".png")
      paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<ReportFile> out;
  for (const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    out.push_back({path.filename().string(), bytes.str()});
  }
  return out;
}

}  // namespace

std::string ShardJson(const TableOneResult& result, const std::vector<TableOneScenario>& scenarios,
                      const std::string& table_path, const planner::ObservationTable& table,
                      const ShardContext& context) {
  const TableOneOptions& o = result.options;
  json listed = json::array();
  for (const TableOneScenario& s : scenarios) {
    listed.push_back({{"name", s.name}, {"pool", s.pool}, {"runs", s.runs.value_or(o.runs)}});
  }
  json extra = json::object();
  for (const auto& [key, value] : context) extra[key] = value;
  json doc = {{"report", "table1-shard"},
              {"tool_version", kVersion},
              {"shard", {{"index", o.shard.index}, {"count", o.shard.count}}},
              {"settings",
               {{"table", table_path},
                {"table_hash", TableHash(table)},
                {"options", OptionsJson(o)},
                {"scenarios", listed},
                {"context", extra}}}};
  // Only in perception mode, as the runs' records, so that other shards stay as they were.
  if (o.mode == "perception") doc["settings"]["loop_table"] = TableContentJson(table);
  json results = json::array();
  for (const ScenarioRuns& s : result.raw) {
    json js = {{"name", s.name}};
    if (s.has_bound) js["clairvoyant"] = {{"value", s.clairvoyant}, {"exact", s.clairvoyant_exact}};
    json runs = json::array();
    for (std::size_t p = 0; p < s.runs.size(); ++p) {
      for (std::size_t r = 0; r < s.runs[p].size(); ++r) {
        if (s.ran[p][r]) runs.push_back(RecordJson(p, s.runs[p][r], o.mode == "perception"));
      }
    }
    js["runs"] = runs;
    results.push_back(js);
  }
  doc["results"] = results;
  return doc.dump(1) + "\n";
}

MergedShards MergeShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("benchmark merge: no shard directories");
  std::vector<ShardFile> shards;
  for (const std::string& dir : dirs) shards.push_back(ReadShard(dir));
  CheckShardSet(shards);
  const ShardFile& first = shards.front();
  const json& settings = first.doc.at("settings");
  MergedShards merged;
  merged.table_path = settings.at("table").get<std::string>();
  const TableOneOptions options = OptionsOf(settings.at("options"));
  const std::size_t num_p = options.planners.size();
  std::vector<ScenarioRuns> raw;
  std::vector<std::vector<std::vector<char>>> filled;
  for (const json& s : settings.at("scenarios")) {
    ScenarioRuns r;
    r.name = s.at("name").get<std::string>();
    r.pool = s.at("pool").get<std::string>();
    const int runs = s.at("runs").get<int>();
    r.runs.assign(num_p, std::vector<RunRecord>(runs));
    r.ran.assign(num_p, std::vector<char>(runs, 1));
    r.has_bound = false;
    filled.emplace_back(num_p, std::vector<char>(runs, 0));
    raw.push_back(std::move(r));
  }
  std::sort(shards.begin(), shards.end(),
            [](const ShardFile& a, const ShardFile& b) { return a.index < b.index; });
  for (const ShardFile& f : shards) {
    const json& results = f.doc.at("results");
    if (results.size() != raw.size())
      throw InputError(f.path + ": results: expected one per scenario");
    for (std::size_t s = 0; s < raw.size(); ++s) {
      const json& js = results[s];
      if (js.contains("clairvoyant")) {
        if (raw[s].has_bound)
          throw InputError(f.path + ": " + raw[s].name + ": a second clairvoyant bound");
        raw[s].has_bound = true;
        raw[s].clairvoyant = js.at("clairvoyant").at("value").get<double>();
        raw[s].clairvoyant_exact = js.at("clairvoyant").at("exact").get<bool>();
      }
      for (const json& jr : js.at("runs")) {
        const std::size_t p = jr.at("planner").get<std::size_t>();
        const RunRecord record =
            RecordOf(jr, f.path + ": " + raw[s].name, options.mode == "perception");
        if (p >= num_p || record.run < 0 || record.run >= static_cast<int>(raw[s].runs[p].size()) ||
            filled[s][p][record.run]) {
          throw InputError(f.path + ": " + raw[s].name + ": run " + std::to_string(record.run) +
                           " out of range or given twice");
        }
        filled[s][p][record.run] = 1;
        raw[s].runs[p][record.run] = record;
      }
    }
    for (ReportFile& picture : PicturesOf(f.dir)) merged.pictures.push_back(std::move(picture));
  }
  for (std::size_t s = 0; s < raw.size(); ++s) {
    if (!raw[s].has_bound)
      throw InputError("benchmark merge: " + raw[s].name + ": no shard holds its bound");
    for (std::size_t p = 0; p < num_p; ++p) {
      for (std::size_t r = 0; r < filled[s][p].size(); ++r) {
        if (!filled[s][p][r]) {
          throw InputError("benchmark merge: " + raw[s].name + " " + options.planners[p] + " run " +
                           std::to_string(r) + ": in no shard");
        }
      }
    }
  }
  std::sort(merged.pictures.begin(), merged.pictures.end(),
            [](const ReportFile& a, const ReportFile& b) { return a.name < b.name; });
  merged.result = AssembleTableOne(options, std::move(raw));
  if (options.mode == "perception") merged.result.table = TableContentOf(settings, first.path);
  return merged;
}

}  // namespace actsee::evaluate
