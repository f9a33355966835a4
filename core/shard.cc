// "I/N" shards (core/shard.h): digits only, so that "-1/2", " 1/2", "1/2x"
// and "1e3/2" are refused rather than read by a lenient number parser.
#include "core/shard.h"

#include <algorithm>

namespace actsee {
namespace {

// A whole number of 1..9 decimal digits (fits an int), or empty.
std::optional<int> Digits(const std::string& s) {
  if (s.empty() || s.size() > 9) return std::nullopt;
  if (!std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  return std::stoi(s);
}

}  // namespace

std::string ShardExpected(const std::string& text) {
  return "expected I/N with 0 <= I < N (0-based, e.g. 0/4), got '" + text + "'";
}

std::optional<Shard> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::optional<int> index = Digits(text.substr(0, slash));
  const std::optional<int> count = Digits(text.substr(slash + 1));
  if (!index || !count || *count < 1 || *index >= *count) return std::nullopt;
  return Shard{*index, *count};
}

}  // namespace actsee
