// The desktop program's self-measurement: which frames count, the report's figures worked out by
// hand from known times, and the slider steps of --sweep-sliders.

#include "app/desktop/telemetry.h"

#include <doctest/doctest.h>

#include <string>

using ks::desktop::Telemetry;

TEST_CASE("nothing measured: no report") {
  Telemetry t;
  CHECK(t.report().empty());
  t.record_frame(3.0, false);  // no dance plays: not counted
  t.record_frame(4.0, true);   // the first dance frame alone is not a figure
  CHECK(t.dance_frames() == 1);
  CHECK(t.report().empty());
}

TEST_CASE("dance frames: the first apart, then mean and the slowest with its frame") {
  Telemetry t;
  t.record_frame(50.0, false);
  t.record_frame(9.0, true);  // frame 0: prepares the dance
  t.record_frame(2.0, true);
  t.record_frame(4.0, true);  // frame 2, the slowest after the first
  t.record_frame(3.0, true);
  // mean of 2, 4, 3 = 3.00; max 4.00 at frame 2; 3 frames after the first.
  CHECK(t.report() ==
        "kinesphere: UI thread CPU time per frame with the dance: first 9.00 ms, then mean "
        "3.00 ms, max 4.00 ms (frame 2) over 3 frames\n");
}

TEST_CASE("slider rebuilds: median, 90th percentile and maximum of the sorted times") {
  Telemetry t;
  for (double ms : {10.0, 1.0, 9.0, 2.0, 8.0, 3.0, 7.0, 4.0, 6.0, 5.0}) t.record_sweep(ms);
  CHECK(t.sweeps() == 10);
  // Sorted 1..10: element 5 is 6, element 9 is 10.
  CHECK(t.report() ==
        "kinesphere: slider rebuilds in the frame: median 6.00 ms, 90% 10.00 ms, max 10.00 ms "
        "over 10 frames\n");
}

TEST_CASE("sweep steps move Style every frame and Posture every fourth") {
  ks::GraphParams p;
  const double t_mg = p.t_mg;
  ks::desktop::set_sweep_sliders(0, p);
  CHECK(p.t_lma == doctest::Approx(0.70));
  CHECK(p.t_mg == t_mg);
  ks::desktop::set_sweep_sliders(3, p);
  CHECK(p.t_lma == doctest::Approx(0.73));
  CHECK(p.t_mg == doctest::Approx(0.85));
  ks::desktop::set_sweep_sliders(7, p);
  CHECK(p.t_mg == doctest::Approx(0.86));
  ks::desktop::set_sweep_sliders(21, p);  // Style goes round: 0.70 again
  CHECK(p.t_lma == doctest::Approx(0.70));
  ks::desktop::set_sweep_sliders(4 * 11 + 3, p);  // Posture goes round too
  CHECK(p.t_mg == doctest::Approx(0.85));
}
