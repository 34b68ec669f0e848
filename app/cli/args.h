#pragma once
// A small command-line parser shared by the subcommands: positional inputs, flags and
// options with a value, with one-line errors for anything unknown or malformed.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "core/base/result.h"

namespace ks::cli {

/// Parsed arguments of one subcommand.
struct ParsedArgs {
  /// Arguments that are not options, in order.
  std::vector<std::string> positional;
  /// Flags that were given (e.g. "--json").
  std::set<std::string> flags;
  /// Options with their value (e.g. "-o" -> "out.csv").
  std::map<std::string, std::string> values;

  /// True when `flag` was given.
  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
  /// The value of `option`, or nothing when it was not given.
  std::optional<std::string> get(const std::string& option) const;
};

/// Parses `args` knowing which names are flags and which take a value. Errors say which option
/// is unknown or lacks its value (without the "kinesphere-cli <command>: " prefix).
Result<ParsedArgs> read_args(const Args& args, const std::set<std::string>& flags,
                             const std::set<std::string>& valued);

/// Reads a finite number given to `option`; the error quotes the text.
Result<double> read_number(const std::string& option, const std::string& text);

/// Reads the whole number given to `option`, in [lo, hi], into `out` (left as it is when the
/// option is not given); the error says the range.
Status read_whole_number(const ParsedArgs& parsed, const std::string& option, double lo, double hi,
                         int64_t& out);

/// Parses `args` knowing which names are flags and which take a value. On error prints one
/// line "kinesphere-cli <command>: ..." to stderr and returns nullopt.
std::optional<ParsedArgs> parse_args(const std::string& command, const Args& args,
                                     const std::set<std::string>& flags,
                                     const std::set<std::string>& valued);

/// Parses a number option; prints an error and returns false when it is not a finite number.
bool parse_number(const std::string& command, const std::string& option, const std::string& text,
                  double& out);

}  // namespace ks::cli
