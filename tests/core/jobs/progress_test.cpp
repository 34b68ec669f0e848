// Tests of core/jobs/progress: stage counters and the cancel flag.

#include "core/jobs/progress.h"

#include <doctest/doctest.h>

TEST_CASE("stage progress rejects nonsense totals and reports 0 before starting") {
  ks::StageProgress p;
  CHECK(p.fraction() == 0.0);
  p.start(-5);  // a negative total is treated as an empty stage
  CHECK(p.total.load() == 0);
  CHECK(p.fraction() == 0.0);
}

TEST_CASE("stage progress counts done of total and restarts from zero") {
  ks::StageProgress p;
  p.start(4);
  p.advance();
  p.advance(2);
  CHECK(p.done.load() == 3);
  CHECK(p.fraction() == doctest::Approx(0.75));
  p.advance(5);  // over-reporting never shows more than 100 %
  CHECK(p.fraction() == 1.0);
  p.start(10);
  CHECK(p.done.load() == 0);
  CHECK(p.total.load() == 10);
}

TEST_CASE("cancel flag is set by request and cleared by reset") {
  ks::CancelFlag flag;
  CHECK_FALSE(flag.requested());
  CHECK_FALSE(ks::cancel_requested(&flag));
  CHECK_FALSE(ks::cancel_requested(nullptr));
  flag.request();
  CHECK(flag.requested());
  CHECK(ks::cancel_requested(&flag));
  flag.reset();
  CHECK_FALSE(flag.requested());
}
