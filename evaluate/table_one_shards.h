// Table I in shards for a batch engine (docs/scaling.md):
// `actsee benchmark ... --shard I/N` runs a deterministic slice of the
// bounds and (planner, scenario, run) cells (evaluate/table_one.h) and
// writes them to shard.json; `actsee benchmark merge` joins N shards into
// exactly the files an unsharded run writes, refusing missing, repeated or
// mismatched shards, as `datagen merge` does.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "evaluate/report_directory.h"
#include "evaluate/table_one.h"
#include "planner/observation_table.h"

namespace actsee::evaluate {

// What the caller adds to the settings every shard must share (the world
// files, perception's model directory, ...), as (key, value) pairs.
using ShardContext = std::vector<std::pair<std::string, std::string>>;

// shard.json of a sharded run (`result` from RunTableOne with
// options.shard): the shared settings (options, scenarios, the table's
// path and content hash, `context`) and this shard's bounds and runs.
std::string ShardJson(const TableOneResult& result, const std::vector<TableOneScenario>& scenarios,
                      const std::string& table_path, const planner::ObservationTable& table,
                      const ShardContext& context);

struct MergedShards {
  TableOneResult result;             // as the unsharded RunTableOne returns it
  std::string table_path;            // as the shards were given it
  std::vector<ReportFile> pictures;  // every shard's pictures_*.png
};

// Reads <dir>/shard.json of every directory. @throws InputError naming the
// file for a shard that is missing, repeated, unreadable or of other
// settings (naming the first setting that differs).
MergedShards MergeShards(const std::vector<std::string>& dirs);

}  // namespace actsee::evaluate
