// The music strip's arithmetic: the nearest beat of a cut, and how its distance is judged.

#include "ui/music_strip.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using ks::ui::BeatFit;

TEST_CASE("the nearest beat: before, after, a tie to the earlier, none") {
  const std::vector<double> beats = {0.5, 1.0, 1.5};
  CHECK(ks::ui::nearest_beat_offset(beats, 0.9) == doctest::Approx(0.1));
  CHECK(ks::ui::nearest_beat_offset(beats, 1.1) == doctest::Approx(-0.1));
  CHECK(ks::ui::nearest_beat_offset(beats, 0.0) == doctest::Approx(0.5));
  CHECK(ks::ui::nearest_beat_offset(beats, 2.0) == doctest::Approx(-0.5));
  CHECK(ks::ui::nearest_beat_offset(beats, 1.25) == doctest::Approx(-0.25));  // tie: 1.0
  CHECK(std::isinf(ks::ui::nearest_beat_offset({}, 1.0)));
}

TEST_CASE("a cut within one frame is on the beat, within three near, else off") {
  // At 30 fps a frame is 1/30 s.
  CHECK(ks::ui::beat_fit(0.0, 30.0) == BeatFit::on_beat);
  CHECK(ks::ui::beat_fit(-1.0 / 30.0, 30.0) == BeatFit::on_beat);
  CHECK(ks::ui::beat_fit(2.0 / 30.0, 30.0) == BeatFit::near);
  CHECK(ks::ui::beat_fit(3.0 / 30.0, 30.0) == BeatFit::near);
  CHECK(ks::ui::beat_fit(0.2, 30.0) == BeatFit::off);
  CHECK(ks::ui::beat_fit(INFINITY, 30.0) == BeatFit::off);
}
