// The Posture slider's histogram (issue 14, point 8): the share of the counted candidates the
// slider's line keeps, on counts worked out by hand, the bin under the line counted in
// proportion to the part of it above the line.

#include "ui/posture_histogram.h"

#include <doctest/doctest.h>

using ks::ui::PostureHistogram;
using ks::ui::share_at_or_above;

TEST_CASE("the posture histogram's share kept above the slider's line, worked out by hand") {
  PostureHistogram h;
  h.lo = 0.5;
  h.counts = {10, 0, 0, 30};  // bins of 0.125: [0.5, 0.625) and [0.875, 1]
  CHECK(share_at_or_above(h, 0.5) == doctest::Approx(1.0));
  CHECK(share_at_or_above(h, 0.7) == doctest::Approx(0.75));  // all of the top bin, 30 of 40
  // The line 0.025 into the top bin keeps 0.1 / 0.125 = 0.8 of its 30: 24 of 40.
  CHECK(share_at_or_above(h, 0.9) == doctest::Approx(0.6));
  // Halfway into the first bin: 5 of its 10, and all 30 above.
  CHECK(share_at_or_above(h, 0.5625) == doctest::Approx(35.0 / 40.0));
  CHECK(share_at_or_above(h, 1.0) == doctest::Approx(0.0));
}

TEST_CASE("a posture histogram with nothing counted keeps no share") {
  PostureHistogram empty;
  CHECK(share_at_or_above(empty, 0.7) == 0.0);
  PostureHistogram zeros;
  zeros.counts = {0, 0, 0};
  CHECK(share_at_or_above(zeros, 0.7) == 0.0);
}
