// Fuzzes label rules (`--labels regex:PATTERN`, a project's label rule): the first line is the
// pattern, the others are clip paths it is searched in. Any text gives labels or an Error, never
// a crash, a hang, an exception or a stack overflow in std::regex.

#include <vector>

#include "core/eval/style_labels.h"
#include "tests/fuzz/fuzz_target.h"

void ks::fuzz::label_rule(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> lines = ks::fuzz::lines_of(ks::fuzz::text_of(data, size));
  // A spec without the prefix is a CSV path, read from disk: label_csv_fuzzer covers its text.
  ks::Result<ks::LabelRule> rule = ks::parse_label_spec("regex:" + lines[0]);
  if (!rule) return;
  lines.erase(lines.begin());
  (void)ks::label_clips(*rule, lines);
}

KS_FUZZ_ENTRY(label_rule)
