#pragma once
// The regular expression of a `regex:PATTERN` label rule, with bounds on what it is given:
// std::regex (ECMAScript) matches by recursive backtracking, so a long subject or a pattern that
// expands to many states overflows the stack, and an ambiguous one (`(a|a)*c`) takes exponential
// time. Patterns are therefore at most kMaxLabelPatternBytes long and may not expand beyond
// kMaxLabelPatternStates (their length times every {n,m} count), file names searched are at
// most kMaxLabelSubjectBytes long (as file systems allow), and a search stops with an error after
// kMaxLabelSearchSteps steps. Within those bounds the matches are std::regex's own.

#include <cstdint>
#include <optional>
#include <regex>
#include <string>

#include "core/base/result.h"

namespace ks {

/// The longest pattern accepted, bytes.
inline constexpr size_t kMaxLabelPatternBytes = 256;
/// The largest expansion accepted: the pattern's length times the product of its {n,m} counts.
inline constexpr uint64_t kMaxLabelPatternStates = 4096;
/// The longest file name searched, bytes (the most common file systems' limit).
inline constexpr size_t kMaxLabelSubjectBytes = 255;
/// The most steps (characters read or passed, counting every backtrack) of one search.
inline constexpr uint64_t kMaxLabelSearchSteps = 2'000'000;

/// Compiles a label pattern within the bounds. Errors start "labels: " and quote the pattern.
Result<std::regex> compile_label_regex(const std::string& pattern);

/// The first capture group of `re` searched in `file_name`, or nothing when it does not match
/// or the group is empty. Errors (a name too long, a search over its step budget) quote the
/// pattern and the name.
Result<std::optional<std::string>> search_label(const std::regex& re, const std::string& pattern,
                                                const std::string& file_name);

}  // namespace ks
