// The analysis panel's stage clocks: a stage is timed from when its counters are first seen
// moving, frozen when it is over, and its remaining time follows the pace so far.

#include <doctest/doctest.h>

#include "ui/stage_timer.h"

using ks::ui::StageTimer;

TEST_CASE("a stage that has not started has no time and no estimate") {
  StageTimer t;
  t.observe(0, 0, 5.0);
  CHECK_FALSE(t.started());
  CHECK_FALSE(t.finished());
  CHECK(t.elapsed(9.0) == 0.0);
  CHECK_FALSE(t.remaining(9.0).has_value());
}

TEST_CASE("the remaining time follows the pace so far") {
  StageTimer t;
  t.observe(0, 100, 10.0);
  CHECK(t.started());
  CHECK_FALSE(t.remaining(11.0).has_value());  // nothing done yet: no pace to go by
  t.observe(25, 100, 12.0);
  CHECK(t.elapsed(12.0) == doctest::Approx(2.0));
  REQUIRE(t.remaining(12.0).has_value());
  CHECK(*t.remaining(12.0) == doctest::Approx(6.0));  // 2 s for 25 items, 75 to go
  CHECK(t.elapsed(13.0) == doctest::Approx(3.0));     // the clock runs between reads
}

TEST_CASE("a finished stage keeps the time it took") {
  StageTimer t;
  t.observe(3, 10, 1.0);
  t.observe(10, 10, 4.0);
  CHECK(t.finished());
  CHECK(t.elapsed(100.0) == doctest::Approx(3.0));
  CHECK(*t.remaining(100.0) == 0.0);
  t.observe(0, 10, 200.0);  // a later read cannot reopen it
  CHECK(t.elapsed(300.0) == doctest::Approx(3.0));
}

TEST_CASE("counters beyond the total are read as the total, and reset starts again") {
  StageTimer t;
  t.observe(12, 10, 2.0);
  CHECK(t.finished());
  t.reset();
  CHECK_FALSE(t.started());
  t.observe(1, 4, 7.0);
  CHECK(t.started());
  CHECK_FALSE(t.finished());
  CHECK(t.elapsed(8.0) == doctest::Approx(1.0));
}
