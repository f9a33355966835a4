// The shared --seed parser and the output-versus-input check of every
// subcommand.
#include "apps/cli_checks.h"

#include <cctype>
#include <charconv>
#include <filesystem>
#include <limits>
#include <optional>
#include <system_error>
#include <vector>

#include "core/error.h"
#include "core/output_paths.h"
#include "core/yaml/rewards_file.h"
#include "planner/object_search.h"
#include "planner/registry.h"

namespace actsee::apps {

std::string ParseSeed(const std::string& text, std::uint64_t* seed) {
  const std::string expected = "expected an integer in 0..18446744073709551615, got '" + text + "'";
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return expected;
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, v, 10);
  if (ec != std::errc() || stop != end) return expected;
  *seed = v;
  return {};
}

CLI::Option* AddSeedOption(CLI::App& cmd, std::uint64_t& seed, const std::string& help,
                           const std::string& name) {
  // The validator runs on the text before CLI11 converts it (with strtoull,
  // which would wrap "-1" and saturate overflow), and hands on the plain
  // decimal form (no leading zeros: strtoull reads "010" as octal).
  CLI::Validator check(
      [](std::string& text) {
        std::uint64_t v = 0;
        std::string why = ParseSeed(text, &v);
        if (why.empty()) text = std::to_string(v);
        return why;
      },
      "UINT64");
  return cmd.add_option(name, seed, help)->transform(check);  // check() could not rewrite
}

CLI::Option* AddShardOption(CLI::App& cmd, std::string& shard, const std::string& help) {
  CLI::Validator check(
      [](std::string& text) { return ParseShard(text) ? std::string() : ShardExpected(text); },
      "I/N");
  return cmd.add_option("--shard", shard, help)->check(check);
}

Shard CheckedShard(const std::string& text) {
  if (text.empty()) return Shard{};
  const std::optional<Shard> shard = ParseShard(text);
  if (!shard) throw CLI::ValidationError("--shard", ShardExpected(text));
  return *shard;
}

namespace {

// A check that an option's value is a decimal integer inside [lo, hi];
// `why` is the message's middle ("an integer >= 1").
CLI::Validator IntegerWithin(long long lo, long long hi, const std::string& why) {
  return CLI::Validator(
      [lo, hi, why](std::string& text) {
        long long v = 0;
        const char* end = text.data() + text.size();
        const auto [stop, ec] = std::from_chars(text.data(), end, v, 10);
        if (text.empty() || ec != std::errc() || stop != end || v < lo || v > hi) {
          return "must be " + why + ", got '" + text + "'";
        }
        return std::string();
      },
      "INT");
}

}  // namespace

void RequireAtLeast(CLI::App& cmd, long long lo, std::initializer_list<const char*> options) {
  for (const char* name : options) {
    cmd.get_option(name)->check(IntegerWithin(lo, std::numeric_limits<long long>::max(),
                                              "an integer >= " + std::to_string(lo)));
  }
}

void RequireBudgetsAtMost(CLI::App& cmd) {
  const auto at_most = [&cmd](const char* name, long long hi) {
    cmd.get_option(name)->check(IntegerWithin(std::numeric_limits<long long>::min(), hi,
                                              "an integer <= " + std::to_string(hi)));
  };
  at_most("--trials", kMaxBudgetCount);
  at_most("--time-ms", kMaxBudgetCount);
  at_most("--max-nodes", planner::kMaxNodePool);
}

void RefuseDirectories(CLI::App& cmd, std::initializer_list<const char*> options) {
  for (const char* name : options) {
    CLI::Validator check(
        [](std::string& text) {
          std::error_code ec;
          if (std::filesystem::is_directory(text, ec))
            return "'" + text + "' is a directory, expected a file";
          return std::string();
        },
        "FILE");
    cmd.get_option(name)->check(check);
  }
}

void CheckOutputsApart(const CLI::App& cmd, std::initializer_list<const char*> outputs) {
  std::vector<NamedPath> ins, outs;
  for (const CLI::Option* opt : cmd.get_options()) {
    if (opt->count() == 0) continue;
    std::string name = opt->get_name();
    if (name.empty()) name = opt->get_name(true);
    bool is_output = false;
    for (const char* o : outputs) is_output = is_output || name == o;
    for (const std::string& value : opt->results()) {
      if (value.empty()) continue;
      if (is_output) {
        outs.push_back({name, value});
      } else {
        std::error_code ec;
        if (std::filesystem::exists(value, ec)) ins.push_back({name, value});
      }
    }
  }
  for (const NamedPath& out : outs) CheckOutputApart(out, ins);
}

int ParseBudgetCount(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) {
    throw InputError(flag + ": expected a whole number, got '" + text + "'");
  }
  if (value < 1 || value > kMaxBudgetCount) {
    throw InputError(flag + ": must be between 1 and " + std::to_string(kMaxBudgetCount) +
                     ", got " + text);
  }
  return static_cast<int>(value);
}

namespace {

// A flag whose value is a number strictly between 0 and 1 that `valid`
// accepts (--target-prior, --discount): one parser, one message.
struct UnitFlag {
  const char* name;
  bool (*valid)(double);
  const char* why;  // said after "strictly between 0 and 1"; may be empty
};

bool ValidPrior(double q) { return planner::IsValidTargetPrior(q); }

constexpr UnitFlag kTargetPriorFlag{"--target-prior", &ValidPrior, ""};
constexpr UnitFlag kDiscountFlag{"--discount", &planner::IsValidDiscount,
                                 " (the bound on moving forever needs gamma < 1)"};

// Why text is not the flag's value; empty when it is.
std::string UnitProblem(const UnitFlag& flag, const std::string& text, double* value) {
  std::size_t used = 0;
  try {
    *value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !flag.valid(*value)) {
    return std::string("must be a number strictly between 0 and 1") + flag.why + ", got '" + text +
           "'";
  }
  return "";
}

// The flag's value; nullopt when text is empty (the flag not given).
std::optional<double> ParseUnit(const UnitFlag& flag, const std::string& text) {
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const std::string why = UnitProblem(flag, text, &value);
  if (!why.empty()) throw InputError(std::string(flag.name) + ": " + why);
  return value;
}

void AddUnitOption(CLI::App& cmd, const UnitFlag& flag, const char* type_name, std::string& text,
                   const std::string& help) {
  CLI::Validator check(
      [flag](std::string& t) {
        double value = 0.0;
        return UnitProblem(flag, t, &value);
      },
      type_name);
  cmd.add_option(flag.name, text, help)->check(check);
}

}  // namespace

std::optional<double> ParseTargetPrior(const std::string& text) {
  return ParseUnit(kTargetPriorFlag, text);
}

void AddTargetPriorOption(CLI::App& cmd, std::string& text) {
  AddUnitOption(cmd, kTargetPriorFlag, "P", text,
                "the belief's prior probability that an object which could be the target is of "
                "the target type, in (0, 1), the rest shared by its shape class's other types "
                "(default: uniform over each shape class, 0.5 for the two-tone boxes; ours: "
                "the paper states no initial belief)");
}

double ParseDiscount(const std::string& text) {
  return ParseUnit(kDiscountFlag, text).value_or(core::kDiscount);
}

void AddDiscountOption(CLI::App& cmd, std::string& text) {
  AddUnitOption(cmd, kDiscountFlag, "G", text,
                "the problem's discount gamma, in (0, 1): the discounted reward, the bounds, "
                "the clairvoyant bound and DESPOT's search all use it (default 0.95, the "
                "paper's)");
}

core::Rewards ParseRewards(const std::string& path) {
  return path.empty() ? core::Rewards::Paper() : yaml::LoadRewards(path);
}

void AddRewardsOption(CLI::App& cmd, std::string& path) {
  cmd.add_option("--rewards", path,
                 "YAML mapping of the problem's rewards to change, any of invalid, same_place, "
                 "move_outside, move_inside_per_cell, find_correct, find_wrong, none_wrong, "
                 "none_correct (the rest the paper's: -10000, -20, -200, -1 per cell, 10, "
                 "-10000, -250, 10; docs/planner.md, \"Rewards\")");
}

}  // namespace actsee::apps
