// Tests of ui/library_columns: the number columns give way to the clip names, on widths worked
// out by hand (numbers 40 px, gaps 10 px).

#include "ui/library_columns.h"

#include <doctest/doctest.h>

TEST_CASE("a wide library panel shows every column beside the names") {
  // 10 + 4 × 50 = 210 px besides the name: 400 − 210 = 190 ≥ 180.
  const ks::ui::LibraryColumns c = ks::ui::library_columns(400, 180, -1, 40, 10);
  CHECK(c.frames);
  CHECK(c.fps);
  CHECK(c.joints);
  CHECK(c.length);
  CHECK_FALSE(c.label);
  CHECK(c.count() == 5);
}

TEST_CASE("after an evaluation the labels push out Joints and FPS, not the clip names") {
  // 180-px names, 60-px labels in 400 px: all four numbers leave 400 − 10 − 70 − 200 = 120;
  // without Joints 170; without FPS too 220 ≥ 180.
  const ks::ui::LibraryColumns c = ks::ui::library_columns(400, 180, 60, 40, 10);
  CHECK(c.label);
  CHECK_FALSE(c.joints);
  CHECK_FALSE(c.fps);
  CHECK(c.frames);
  CHECK(c.length);
  CHECK(c.count() == 4);
}

TEST_CASE("in a very narrow panel only the name and the label stay") {
  const ks::ui::LibraryColumns c = ks::ui::library_columns(200, 180, 60, 40, 10);
  CHECK(c.label);
  CHECK_FALSE(c.frames);
  CHECK_FALSE(c.fps);
  CHECK_FALSE(c.joints);
  CHECK_FALSE(c.length);
  CHECK(c.count() == 2);
}
