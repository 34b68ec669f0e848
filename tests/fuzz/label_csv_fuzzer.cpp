// Fuzzes the label table reader (`--labels labels.csv`): any text gives a table or an Error
// naming the line, never a crash, a hang or an exception; a table that reads must label clips
// named as its rows and others.

#include <vector>

#include "core/eval/style_labels.h"
#include "tests/fuzz/fuzz_target.h"

void ks::fuzz::label_csv(const std::uint8_t* data, std::size_t size) {
  ks::Result<ks::LabelRule> rule = ks::parse_label_csv(ks::fuzz::text_of(data, size), "labels.csv");
  if (!rule) return;
  std::vector<std::string> clips = {"/library/dance/05_01.bvh", "05_02.bvh", "walk"};
  for (size_t r = 0; r < rule->files.size() && r < 8; ++r) clips.push_back(rule->files[r]);
  (void)ks::label_clips(*rule, clips);
}

KS_FUZZ_ENTRY(label_csv)
