// The provenance record a pipeline stage stores beside its outputs
// (provenance.json): the tool version, the stage's settings, the content hash
// of every input and of every output file. A stage is up to date when the
// record it would write now equals the stored one and its outputs still hash
// as recorded; otherwise StaleReason says why it must run again.
#pragma once

#include <map>
#include <string>

namespace actsee::pipeline {

inline constexpr const char* kProvenanceFile = "provenance.json";
inline constexpr const char* kProvenanceFormat = "actsee-stage-provenance";
inline constexpr int kProvenanceVersion = 1;

struct Provenance {
  std::string stage;
  std::string tool_version;
  std::map<std::string, std::string> settings;  // name -> value, as text
  std::map<std::string, std::string> inputs;    // label -> content hash
  std::map<std::string, std::string> outputs;   // file relative to the output directory -> hash
  double seconds = 0.0;                         // informative only: never compared
};

std::string ProvenanceToJson(const Provenance& provenance);
// @throws InputError naming the file and the field of a malformed record.
Provenance ParseProvenance(const std::string& text, const std::string& file);

// Why the stage whose current record is `wanted` (outputs not filled in)
// must run in output directory `out_dir`; empty when it is up to date. Never
// throws: an unreadable record is a reason to re-run.
std::string StaleReason(const Provenance& wanted, const std::string& out_dir);

}  // namespace actsee::pipeline
