#pragma once
// Style labels of library clips, for evaluation only (LMA_SPEC §10.2: labels are never used to
// build or walk a graph). A label spec is either `regex:PATTERN`, whose first capture group,
// searched in each clip's file name, is the clip's label, or the path of a CSV file with rows
// `file,label` (an optional header row `file,label`), where `file` names a clip by its path as
// analysed, its file name, or its file name without extension.

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// A parsed label spec, ready to be applied to clips.
struct LabelRule {
  /// How labels are found.
  enum class Kind {
    /// The first capture group of `pattern`, searched in the clip's file name.
    regex,
    /// The label of the clip's row in a `file,label` table.
    table,
  };
  /// How labels are found.
  Kind kind = Kind::regex;
  /// The regular expression (ECMAScript syntax) for Kind::regex.
  std::string pattern;
  /// Where the table was read from, for Kind::table (used in messages).
  std::string source;
  /// The table's file column, in file order, for Kind::table.
  std::vector<std::string> files;
  /// The table's label column, parallel to `files`.
  std::vector<std::string> labels;
};

/// Parses a spec: `regex:PATTERN` is checked (valid syntax, at least one capture group);
/// anything else is read as a CSV path. Errors name the file and line of a bad CSV row.
Result<LabelRule> parse_label_spec(const std::string& spec);

/// Parses the text of a `file,label` CSV (`name` is used in messages, "name:line: ...").
Result<LabelRule> parse_label_csv(const std::string& text, const std::string& name);

/// Labels of the clips of a library.
struct ClipLabels {
  /// Distinct label names, sorted; label index l means names[l].
  std::vector<std::string> names;
  /// Label index of each clip, or −1 when the rule gave it none.
  std::vector<int32_t> clip_label;
  /// Clips of each label (parallel to `names`).
  std::vector<int32_t> label_clip_count;
  /// Clips without a label (file names), in clip order.
  std::vector<std::string> unlabelled;
  /// Table rows whose file matched no clip (the file cell as written), in table order.
  std::vector<std::string> unmatched_entries;
};

/// Applies a rule to clips given by the paths they were analysed from. Fails when a table
/// gives one clip two different labels.
Result<ClipLabels> label_clips(const LabelRule& rule, const std::vector<std::string>& clip_paths);

/// Splits one CSV line into cells (RFC 4180 quotes; a trailing '\r' is dropped). Fails on an
/// unterminated quote.
Result<std::vector<std::string>> split_csv_line(const std::string& line);

}  // namespace ks
