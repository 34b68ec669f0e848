// Fuzzes the label distance reader (`eval --distances D.csv`): any text gives a table or an Error
// naming the line, never a crash, a hang or an exception; a table that reads must give the
// distance matrix of its own labels.

#include <cstdlib>

#include "core/eval/label_distance.h"
#include "tests/fuzz/fuzz_target.h"

void ks::fuzz::label_distances(const std::uint8_t* data, std::size_t size) {
  ks::Result<ks::LabelDistances> table =
      ks::parse_label_distances(ks::fuzz::text_of(data, size), "distances.csv");
  if (!table) return;
  std::vector<std::string> labels = table->labels;
  labels.push_back("no such label");
  if (ks::label_distance_matrix(*table, labels)) std::abort();  // the last label is missing
  labels.pop_back();
  if (!ks::label_distance_matrix(*table, labels)) std::abort();
  if (!ks::unused_table_labels(*table, labels).empty()) std::abort();
}

KS_FUZZ_ENTRY(label_distances)
