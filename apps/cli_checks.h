// Checks every subcommand shares: one parser for --seed (unsigned
// 64-bit, out-of-range refused as a usage error), and the refusal of an
// output that is, lies inside or contains one of the command's inputs.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>

#include "core/rewards.h"
#include "core/shard.h"

namespace actsee::apps {

// Adds --seed (or `name`) to cmd: a decimal integer in 0..2^64-1. "-1", "2^64",
// "18446744073709551616", "0x10" and "1e3" are usage errors (exit 2) that
// name the option; nothing wraps or saturates.
CLI::Option* AddSeedOption(CLI::App& cmd, std::uint64_t& seed, const std::string& help,
                           const std::string& name = "--seed");

// Adds --shard to cmd: "I/N", shard I of N, 0-based (core/shard.h). Any
// other text ("0/0", "3/2", "-1/2", "a/b") is a usage error (exit 2) with
// the one message every command gives for it.
CLI::Option* AddShardOption(CLI::App& cmd, std::string& shard, const std::string& help);

// The shard of a value AddShardOption has checked ("" is the whole run, 0/1).
Shard CheckedShard(const std::string& text);

// The seed check on its own: empty when text is a valid seed (and *seed
// holds it), else the reason.
std::string ParseSeed(const std::string& text, std::uint64_t* seed);

// Adds to each named option of cmd a check that its value is a decimal
// integer >= lo: a usage error (exit 2) naming the option otherwise, with
// the number as the user wrote it ("--runs: must be an integer >= 1, got
// '0'"). For options stored as text and parsed later, too.
void RequireAtLeast(CLI::App& cmd, long long lo, std::initializer_list<const char*> options);

// The largest --trials and --time-ms (plan, benchmark; ParseBudgetCount).
inline constexpr long long kMaxBudgetCount = 100000000;

// Adds the upper bounds of plan's and benchmark's budget and pool options:
// --trials and --time-ms at most kMaxBudgetCount, --max-nodes at most
// planner::kMaxNodePool, each a usage error (exit 2) naming the option, as
// RequireAtLeast's lower bounds are ("--max-nodes: must be an integer <=
// 20000000, got '30000000'").
void RequireBudgetsAtMost(CLI::App& cmd);

// Adds to each named option a check that its value is not a directory (a
// usage error naming the option); a value that does not exist is left to
// the command, which may give it a meaning (builtin:synthetic).
void RefuseDirectories(CLI::App& cmd, std::initializer_list<const char*> options);

// Refuses (InputError, exit 1) an output that is, lies inside or contains
// an input (core/output_paths.h). The outputs are the options of cmd named
// in `outputs` ("--out", "--trace"); every other option or argument given on
// the command line whose value names an existing file or directory is an
// input. Call it first thing in the command's callback.
void CheckOutputsApart(const CLI::App& cmd, std::initializer_list<const char*> outputs);

// A budget or pool size given as text (--trials, --time-ms, --max-nodes of
// plan and benchmark): a whole number in 1..kMaxBudgetCount.
// @throws InputError naming the flag and the text.
int ParseBudgetCount(const std::string& flag, const std::string& text);

// The belief's prior P(target type) of --target-prior (plan, benchmark):
// empty text gives none (the uniform prior); else a number in (0, 1).
// @throws InputError naming the flag.
std::optional<double> ParseTargetPrior(const std::string& text);
// Adds --target-prior to cmd, into text (ParseTargetPrior reads it).
void AddTargetPriorOption(CLI::App& cmd, std::string& text);

// The problem's discount of --discount (plan, benchmark): empty text gives
// the paper's 0.95 (core::kDiscount); else a number in (0, 1).
// @throws InputError naming the flag.
double ParseDiscount(const std::string& text);
// Adds --discount to cmd, into text (ParseDiscount reads it): a value
// outside (0, 1) is a usage error (exit 2) naming the option.
void AddDiscountOption(CLI::App& cmd, std::string& text);

// The problem's rewards of --rewards FILE (plan, benchmark): empty gives
// the paper's; else the file's (yaml::LoadRewards: a YAML mapping of any
// subset of core::Rewards' fields). @throws InputError naming the file and
// the key.
core::Rewards ParseRewards(const std::string& path);
// Adds --rewards to cmd, into path (ParseRewards reads it).
void AddRewardsOption(CLI::App& cmd, std::string& path);

}  // namespace actsee::apps
