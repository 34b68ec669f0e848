#pragma once
// The blind A/B study of the paper's §6, as a user runs it on their own library: pairs of short
// dances, one walked on the Motion Graph and one on the LMA Motion Graph, shown side by side in
// a seeded random left/right order; the viewer picks the one that keeps its character better, or
// says they cannot tell. Each answer is one CSV row; the answers are summarised as preference
// shares with Wilson score intervals (the paper's 67.5 % is 27 of 40 answers for LMA MG).
//
// Sections: the pairs, the answers and their CSV rows, the summary.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace ks {

// ---- The pairs ----------------------------------------------------------------------------------

/// One pair of the study: which dance goes on which side, and the seed both are composed with.
struct AbPair {
  /// Pair number, from 1.
  int32_t pair = 1;
  /// Seed of both dances of the pair (their common start and the policy's draws).
  uint64_t seed = 1;
  /// True when the LMA MG dance is on the left (and the MG dance on the right).
  bool lma_left = false;
};

/// Pair `pair` (from 1) of the study seeded with `study_seed`: the dances' seed is
/// study_seed + pair − 1, and the side of the LMA MG dance a seeded coin flip that depends on
/// both only, so a study replays in the same order however it was interrupted.
AbPair ab_pair(uint64_t study_seed, int32_t pair);

// ---- The answers
// ----------------------------------------------------------------------------------

/// What the viewer answered for a pair.
enum class AbChoice {
  /// The left dance keeps its character better.
  left,
  /// The right dance keeps its character better.
  right,
  /// The viewer cannot tell them apart.
  cannot_tell,
};

/// One answer: a row of the results file.
struct AbAnswer {
  /// The pair shown.
  AbPair pair;
  /// The viewer's choice.
  AbChoice choice = AbChoice::cannot_tell;
  /// Seconds from showing the pair to the answer, at least 0.
  double seconds = 0.0;
};

/// The method the answer prefers: "lmamg", "mg", or "none" for cannot_tell.
const char* preferred_method(const AbAnswer& answer);

/// The first line of a results file, without a newline:
/// "pair,seed,left,right,choice,preferred,seconds".
std::string_view ab_csv_header();
/// One answer as a CSV line with a newline, e.g. "3,7,lmamg,mg,left,lmamg,12.40\n".
std::string ab_csv_line(const AbAnswer& answer);
/// Parses a results file's text (header first, then one answer a line; blank lines and CRLF
/// allowed). Errors name `file` and the line: a wrong header, a wrong number of fields, a value
/// out of place, or a "preferred" that contradicts the sides and the choice.
Result<std::vector<AbAnswer>> parse_ab_csv(std::string_view text, const std::string& file);
/// Adds `answer` to the results file at `path`, creating it with its header when missing. The
/// existing rows are read and checked first (a file that is not a results file is left alone),
/// and the whole file is written atomically, so a crash leaves the old rows or the new ones.
Status append_ab_answer(const std::string& path, const AbAnswer& answer);

// ---- The summary
// ----------------------------------------------------------------------------------

/// A share with its 95 % Wilson score interval.
struct WilsonShare {
  /// Answers counted.
  int64_t count = 0;
  /// All answers.
  int64_t total = 0;
  /// count / total (0 without answers).
  double share = 0.0;
  /// Lower end of the interval, in [0, 1] (0 without answers).
  double low = 0.0;
  /// Upper end of the interval, in [0, 1] (1 without answers).
  double high = 1.0;
};

/// z of a two-sided 95 % normal interval.
inline constexpr double kWilsonZ95 = 1.959963984540054;

/// The Wilson score interval of `count` successes in `total` trials (0 ≤ count ≤ total):
/// (p + z²/2n ± z √(p(1−p)/n + z²/4n²)) / (1 + z²/n). With no trials the interval is [0, 1].
WilsonShare wilson_share(int64_t count, int64_t total, double z = kWilsonZ95);

/// The preference shares of a study's answers, each over all answers.
struct AbSummary {
  /// Answers preferring the LMA MG dance.
  WilsonShare lmamg;
  /// Answers preferring the MG dance.
  WilsonShare mg;
  /// Answers that could not tell.
  WilsonShare cannot_tell;
  /// How often the left dance was picked (a viewer always picking one side shows here).
  int64_t left = 0;
  /// Mean seconds an answer took (0 without answers).
  double mean_seconds = 0.0;
};

/// Summarises `answers`.
AbSummary summarize_ab(const std::vector<AbAnswer>& answers);

}  // namespace ks
