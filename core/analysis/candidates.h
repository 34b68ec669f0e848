#pragma once
// The candidate transition table: every local minimum of the posture distance that is similar
// enough to become a Motion Graph edge, as a structure of arrays. The posture analysis fills the
// posture columns; the style analysis fills s_body … s_space later (NaN until then).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// One candidate as a plain value (for building the table and for reading single rows).
struct Candidate {
  /// Index of the source clip in the analysed library.
  int32_t src_clip = 0;
  /// Anchor frame of the source window in the source clip (30 fps frame index).
  int32_t src_frame = 0;
  /// Index of the destination clip in the analysed library.
  int32_t dst_clip = 0;
  /// Anchor frame of the destination window in the destination clip (30 fps frame index).
  int32_t dst_frame = 0;
  /// Posture distance D between the two windows, m².
  float distance = 0.0f;
  /// Rotation about +y (radians) of the alignment that maps the destination window onto the
  /// source window (LMA_SPEC §9.2); used to place the destination clip when blending.
  float theta = 0.0f;
  /// Translation along x of that alignment, metres.
  float x0 = 0.0f;
  /// Translation along z of that alignment, metres.
  float z0 = 0.0f;
  /// Posture correlation P = 1 − (D − D_min)/(D_max − D_min) over the library, in [0, 1].
  float posture = 0.0f;
  /// BODY style similarity; NaN until the style analysis ran.
  float s_body = 0.0f;
  /// EFFORT style similarity; NaN until the style analysis ran.
  float s_effort = 0.0f;
  /// SHAPE style similarity; NaN until the style analysis ran.
  float s_shape = 0.0f;
  /// SPACE style similarity; NaN until the style analysis ran.
  float s_space = 0.0f;
};

/// All candidates, one entry per column array; row k of the table is element k of every array.
/// Rows are sorted by (src_clip, src_frame, dst_clip, dst_frame).
struct CandidateTable {
  /// Index of the source clip per row.
  std::vector<int32_t> src_clip;
  /// Source anchor frame per row.
  std::vector<int32_t> src_frame;
  /// Index of the destination clip per row.
  std::vector<int32_t> dst_clip;
  /// Destination anchor frame per row.
  std::vector<int32_t> dst_frame;
  /// Posture distance D per row, m².
  std::vector<float> distance;
  /// Alignment rotation per row, radians (maps the destination window onto the source window).
  std::vector<float> theta;
  /// Alignment translation along x per row, metres.
  std::vector<float> x0;
  /// Alignment translation along z per row, metres.
  std::vector<float> z0;
  /// Posture correlation P per row.
  std::vector<float> posture;
  /// BODY style similarity per row (NaN until computed).
  std::vector<float> s_body;
  /// EFFORT style similarity per row (NaN until computed).
  std::vector<float> s_effort;
  /// SHAPE style similarity per row (NaN until computed).
  std::vector<float> s_shape;
  /// SPACE style similarity per row (NaN until computed).
  std::vector<float> s_space;

  /// Number of rows.
  size_t size() const { return src_clip.size(); }
  /// True when the table has no row.
  bool empty() const { return src_clip.empty(); }
  /// Reserves room for `rows` rows in every column.
  void reserve(size_t rows);
  /// Removes every row.
  void clear();
  /// Appends one row (style columns taken from `c`).
  void push_back(const Candidate& c);
  /// Row `k` as a value.
  Candidate row(size_t k) const;
};

/// Calls f on every column of the table, in storage order (src_clip, src_frame, dst_clip,
/// dst_frame, distance, theta, x0, z0, posture, s_body, s_effort, s_shape, s_space), so code that
/// treats all columns alike lists them in one place.
template <class Table, class F>
void for_each_column(Table& t, F&& f) {
  f(t.src_clip);
  f(t.src_frame);
  f(t.dst_clip);
  f(t.dst_frame);
  f(t.distance);
  f(t.theta);
  f(t.x0);
  f(t.z0);
  f(t.posture);
  f(t.s_body);
  f(t.s_effort);
  f(t.s_shape);
  f(t.s_space);
}

/// Checks that every column has the same length.
Status validate_candidate_table(const CandidateTable& table);

}  // namespace ks
