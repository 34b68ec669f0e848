#pragma once
// Distances between style labels (LMA_SPEC §10.1–10.2): the cost of a transition between clips
// of two labels. Read from a CSV matrix whose header row and first column hold the labels in the
// same order (the top-left cell is free text), or the default: 0 between equal labels, 1 between
// different ones. Labels are matched case-insensitively.

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// A symmetric table of label distances.
struct LabelDistances {
  /// Labels in table order.
  std::vector<std::string> labels;
  /// distances[a * labels.size() + b]: distance between labels a and b (symmetric, zero
  /// diagonal, finite, ≥ 0).
  std::vector<double> distances;
  /// Where it was read from ("" for the default table; used in messages).
  std::string source;

  /// Index of a label (case-insensitive), or −1.
  int32_t find(const std::string& label) const;
  /// Distance between table labels a and b.
  double at(int32_t a, int32_t b) const { return distances[a * labels.size() + b]; }
};

/// Parses a CSV matrix (`name` is used in messages, "name:line: ..."). Checks: a header row of
/// n labels and n rows of a label followed by n numbers, the row labels equal to the header's in
/// order, unique labels, finite non-negative numbers, a zero diagonal and symmetry (within
/// 1e-9).
Result<LabelDistances> parse_label_distances(const std::string& text, const std::string& name);

/// Reads and parses a CSV matrix file. Errors name the file (and line).
Result<LabelDistances> read_label_distances(const std::string& path);

/// The default table over `labels`: 0 for the same label, 1 for different ones.
LabelDistances unit_label_distances(const std::vector<std::string>& labels);

/// The distance matrix between the clip label indices of `clip_label_names` (row-major,
/// n × n for n names), looked up in `table`. Fails, naming the table, when a name is missing.
Result<std::vector<double>> label_distance_matrix(const LabelDistances& table,
                                                  const std::vector<std::string>& clip_label_names);

/// Table labels that none of `clip_label_names` matches (case-insensitive), in table order.
std::vector<std::string> unused_table_labels(const LabelDistances& table,
                                             const std::vector<std::string>& clip_label_names);

}  // namespace ks
