#include "ui/library_columns.h"

namespace ks::ui {

LibraryColumns library_columns(float table_width, float name_width, float label_width,
                               float number_width, float spacing) {
  LibraryColumns c;
  c.label = label_width >= 0.0f;
  auto name_room = [&] {
    const int numbers = c.frames + c.fps + c.joints + c.length;
    const float label = c.label ? label_width + spacing : 0.0f;
    return table_width - spacing - label - static_cast<float>(numbers) * (number_width + spacing);
  };
  // Least useful first: the tooltip names every figure anyway.
  for (bool* column : {&c.joints, &c.fps, &c.frames, &c.length}) {
    if (name_room() >= name_width) break;
    *column = false;
  }
  return c;
}

}  // namespace ks::ui
