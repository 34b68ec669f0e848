#pragma once
// Which columns the library's clip table shows in the panel's width (issue 14, point 14): the
// clip names must stay readable, so once the labels of an evaluation join them the number
// columns give way, least useful first (Joints, FPS, Frames, Length), instead of the names being
// squeezed to "dat". The clip's tooltip still gives its frames and rates.

namespace ks::ui {

/// The optional columns of the clip table (the name is always shown).
struct LibraryColumns {
  /// Frames in the source file.
  bool frames = true;
  /// The source file's frame rate.
  bool fps = true;
  /// Joints of the skeleton.
  bool joints = true;
  /// Playing time.
  bool length = true;
  /// The evaluation's label (when the library is labelled, always shown).
  bool label = false;

  /// Number of columns, the name's included.
  int count() const { return 1 + frames + fps + joints + length + label; }
};

/// The columns that leave the name column at least `name_width` pixels (the widest name, or as
/// much as there is) in a table `table_width` wide; `label_width` is the widest label (< 0: no
/// labels), `number_width` the width of one number column, `spacing` the gap per column.
LibraryColumns library_columns(float table_width, float name_width, float label_width,
                               float number_width, float spacing);

}  // namespace ks::ui
