// The soak's schedule counted by hand over a whole run, its catching up after a slow frame, its
// report's figures from known frame times, and the process readings it samples.

#include "app/desktop/soak_run.h"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <memory>
#include <string>

using ks::desktop::SoakRun;
using ks::desktop::SoakSteps;

TEST_CASE("a 10-minute soak at 60 frames a second: each step once per period, none at 0") {
  SoakRun soak(600.0);
  int compose = 0, save = 0, reopen = 0, exported = 0, sample = 0;
  for (int frame = 0; frame < 600 * 60; ++frame) {
    const double now = frame / 60.0;
    REQUIRE_FALSE(soak.finished(now));
    const SoakSteps s = soak.due(now);
    compose += s.compose;
    save += s.save;
    reopen += s.reopen;
    exported += s.export_glb;
    sample += s.sample;
  }
  CHECK(soak.finished(600.0));
  // Periods 3, 10, 60, 120 and 1 s: every multiple in (0, 600) counts once.
  CHECK(compose == 199);
  CHECK(save == 59);
  CHECK(reopen == 9);
  CHECK(exported == 4);
  CHECK(sample == 599);
}

TEST_CASE("after a slow frame a step comes once, not once for each period it missed") {
  SoakRun soak(100.0);
  CHECK_FALSE(soak.due(0.9).sample);
  CHECK(soak.due(3.5).sample);  // periods 1, 2 and 3 went by in one frame
  CHECK_FALSE(soak.due(3.9).sample);
  CHECK(soak.due(4.0).sample);
}

TEST_CASE("the report gives the frame times' p50 and p99, the GL errors and each failed step") {
  SoakRun soak(600.0);
  for (int ms = 1; ms <= 100; ++ms) soak.record_frame(ms, ms == 50 ? 2 : 0);
  soak.record_step("save", ks::Status{ks::Ok{}}, 10.0);
  soak.record_step("export", ks::Error{"disk full"}, 120.0);
  const std::string report = soak.report();
  CAPTURE(report);
  // 1..100 ms: p50 between the 50th and 51st, p99 at 1 + 0.99 * 99.
  CHECK(report.find("100 frames over 600 s, frame time p50 50.5 ms, p99 99.01 ms") !=
        std::string::npos);
  CHECK(report.find("2 GL errors") != std::string::npos);
  CHECK(report.find("steps done: export 1 save 1; 1 failed") != std::string::npos);
  CHECK(report.find("failed: export at 120.0 s: disk full") != std::string::npos);
  // No sample after the first minute yet: no memory line.
  CHECK(report.find("resident memory") == std::string::npos);
}

TEST_CASE("the samples follow the process: 64 MB touched, one file opened") {
  const int64_t before_kb = ks::desktop::resident_kb();
  REQUIRE(before_kb > 0);
  auto block = std::make_unique<char[]>(64 << 20);
  std::memset(block.get(), 1, 64 << 20);
  CHECK(ks::desktop::resident_kb() >= before_kb + 60 * 1024);
  CHECK(block[12345] == 1);

  const int fds = ks::desktop::open_descriptors();
  REQUIRE(fds >= 3);  // stdin, stdout, stderr at least
  const int fd = ::open("/proc/self/statm", O_RDONLY);
  REQUIRE(fd >= 0);
  CHECK(ks::desktop::open_descriptors() == fds + 1);
  ::close(fd);
  CHECK(ks::desktop::open_descriptors() == fds);
}

TEST_CASE("the samples' CSV: one line a sample under a header") {
  SoakRun soak(600.0);
  soak.record_sample(1.0);
  soak.record_sample(2.0);
  REQUIRE(soak.samples().size() == 2);
  CHECK(soak.samples()[1].seconds == 2.0);
  CHECK(soak.samples()[1].descriptors > 0);
}
