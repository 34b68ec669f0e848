// The timeline strip's arithmetic: frames map to x and back, segments tile the strip, and the
// cut nearest the playhead or a click is found.

#include "ui/timeline_geometry.h"

#include <doctest/doctest.h>

#include <vector>

using ks::ui::TimelineScale;

TEST_CASE("an empty dance or strip maps everything to frame 0 and draws no segment") {
  const TimelineScale empty{10.0f, 100.0f, 0};
  CHECK(empty.frame_at(50.0f) == 0);
  CHECK(empty.x_of(5.0) == 10.0f);
  const TimelineScale narrow{10.0f, 0.0f, 100};
  CHECK(narrow.frame_at(10.0f) == 0);
  CHECK(ks::ui::segment_spans(std::vector<int64_t>{}, empty).empty());
  CHECK(ks::ui::segment_spans(std::vector<int64_t>{0}, empty).empty());
  CHECK(ks::ui::nearest_cut(std::vector<int64_t>{0, 50}, 10) == -1);  // one segment, no cut
  CHECK(ks::ui::cut_at_x(std::vector<int64_t>{0, 50}, empty, 10.0f, 5.0f) == -1);
}

TEST_CASE("frames map to x and back, clamped to the dance") {
  const TimelineScale s{100.0f, 400.0f, 200};  // 2 px per frame
  CHECK(s.x_of(0) == doctest::Approx(100.0f));
  CHECK(s.x_of(200) == doctest::Approx(500.0f));
  CHECK(s.x_of(50.5) == doctest::Approx(201.0f));
  for (int64_t f = 0; f < 200; ++f) {
    CHECK(s.frame_at(s.x_of(static_cast<double>(f)) + 0.5f) == f);
  }
  CHECK(s.frame_at(99.0f) == 0);
  CHECK(s.frame_at(-1e9f) == 0);
  CHECK(s.frame_at(501.0f) == 199);
  CHECK(s.frame_at(1e30f) == 199);
}

TEST_CASE("segment spans tile the strip in order") {
  const std::vector<int64_t> starts{0, 90, 180, 300};
  const TimelineScale s{0.0f, 600.0f, 300};
  const auto spans = ks::ui::segment_spans(starts, s);
  REQUIRE(spans.size() == 3);
  CHECK(spans[0].x_begin == 0.0f);
  CHECK(spans[0].x_end == doctest::Approx(180.0f));
  CHECK(spans[1].x_begin == spans[0].x_end);
  CHECK(spans[2].x_end == doctest::Approx(600.0f));
}

TEST_CASE("the nearest cut to the playhead, ties to the earlier cut") {
  const std::vector<int64_t> starts{0, 100, 200, 300, 400};  // cuts at 100, 200, 300
  CHECK(ks::ui::nearest_cut(starts, 0) == 0);
  CHECK(ks::ui::nearest_cut(starts, 149) == 0);
  CHECK(ks::ui::nearest_cut(starts, 150) == 0);  // tie
  CHECK(ks::ui::nearest_cut(starts, 151) == 1);
  CHECK(ks::ui::nearest_cut(starts, 200) == 1);
  CHECK(ks::ui::nearest_cut(starts, 399) == 2);
  CHECK(ks::ui::nearest_cut(starts, 10000) == 2);
}

TEST_CASE("a click near a cut marker finds that cut, else none") {
  const std::vector<int64_t> starts{0, 100, 104, 300};  // cuts at 100 and 104 (x 100 and 104)
  const TimelineScale s{0.0f, 300.0f, 300};
  CHECK(ks::ui::cut_at_x(starts, s, 101.0f, 4.0f) == 0);
  CHECK(ks::ui::cut_at_x(starts, s, 103.5f, 4.0f) == 1);
  CHECK(ks::ui::cut_at_x(starts, s, 102.0f, 4.0f) == 0);  // tie
  CHECK(ks::ui::cut_at_x(starts, s, 150.0f, 4.0f) == -1);
  CHECK(ks::ui::cut_at_x(starts, s, 300.0f, 4.0f) == -1);  // the end is not a cut
}
