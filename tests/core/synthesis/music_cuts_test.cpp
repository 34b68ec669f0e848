// Where a segment's end lands on the music: the nearest cut time within the warp's reach
// (±warp/3 of the segment's length), or within one frame without warping, on hand-made times.

#include <doctest/doctest.h>

#include "core/synthesis/music_cuts.h"

using namespace ks;

TEST_CASE("a segment's end lands on the music time nearest it within the warp's reach") {
  MusicCuts music;
  music.times = {1.0, 2.0, 3.0};
  music.warp = 0.15;
  // 30 frames from 0: reach ±0.05 s around 1.0 s.
  MusicCutLanding on = land_on_music(music, 0.0, 30);
  CHECK(on.index == 0);
  CHECK(on.time == 1.0);
  // 33 frames from 0.9: the end 2.0 is a beat.
  CHECK(land_on_music(music, 0.9, 33).index == 1);
  // 33 frames from 0: the end 1.1 is out of reach (±0.055).
  on = land_on_music(music, 0.0, 33);
  CHECK(on.index == -1);
  CHECK(on.time == doctest::Approx(1.1));
  // Two equally near: the earlier.
  music.times = {0.75, 1.25};
  music.warp = 0.75;
  CHECK(land_on_music(music, 0.0, 30).index == 0);
  // Without warping: within one frame, and the cut stays where it is.
  music.times = {1.0, 2.0};
  music.warp = 0.0;
  on = land_on_music(music, 0.01, 30);
  CHECK(on.index == 0);
  CHECK(on.time == doctest::Approx(1.01));
  CHECK(land_on_music(music, 0.0, 32).index == -1);
}
