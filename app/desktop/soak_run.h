#pragma once
// --soak SECONDS: the program drives itself for a long run, as a busy user would, and records
// whether it holds up. Each frame the sliders move (as --sweep-sliders does); every few seconds
// the dance is composed anew, the project is saved every 10 s and reopened every minute, and a
// glTF export runs every two minutes. Once a second it samples the resident memory and the open
// file descriptors; every frame its wall time and the GL errors. benchmarks/soak.sh runs it and
// docs/RELIABILITY.md quotes its report.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace ks::desktop {

/// How often the scripted steps come, in seconds.
struct SoakSchedule {
  double compose = 3.0;
  double save = 10.0;
  double reopen = 60.0;
  double export_glb = 120.0;
  double sample = 1.0;
};

/// The steps due in one frame.
struct SoakSteps {
  bool compose = false;
  bool save = false;
  bool reopen = false;
  bool export_glb = false;
  bool sample = false;
};

/// One sample of the process, once a second.
struct SoakSample {
  double seconds = 0.0;  // since the soak began
  int64_t resident_kb = 0;
  int descriptors = 0;
};

/// Resident memory of this process in kB (/proc/self/statm), or -1 where it cannot be read.
int64_t resident_kb();
/// Open file descriptors of this process (/proc/self/fd), or -1 where they cannot be listed.
int open_descriptors();

/// The soak's clock, steps and records.
class SoakRun {
 public:
  /// A soak of `seconds` with the steps of `schedule`.
  SoakRun(double seconds, SoakSchedule schedule = {});
  /// The steps due at `now` (seconds since the soak began), each counted once per period: a
  /// step is due in the first frame at or after each multiple of its period (not at 0).
  SoakSteps due(double now);
  /// True once the soak has run its time.
  bool finished(double now) const { return now >= seconds_; }
  /// Records one frame: its wall time and the GL errors it raised.
  void record_frame(double ms, int gl_errors);
  /// Records one step done and its outcome: a failure is kept for the report.
  void record_step(const char* step, const Status& outcome, double now);
  /// Records one sample of the process at `now`.
  void record_sample(double now);
  /// The samples so far.
  const std::vector<SoakSample>& samples() const { return samples_; }
  /// The summary printed at the end: frames and their p50/p99 wall time, GL errors, the steps
  /// done and failed, resident memory and descriptors after the first minute and at the end
  /// (growth in %), and whether the targets hold (memory ≤ 5 %, descriptors not at all).
  std::string report() const;
  /// Writes the samples as CSV (seconds,resident_kb,descriptors), atomically.
  Status write_samples(const std::string& path) const;

 private:
  // A step that comes every `period` seconds: `done` periods have been counted.
  struct Periodic {
    double period = 1.0;
    int64_t done = 0;
    bool due(double now);
  };
  double seconds_;
  Periodic compose_, save_, reopen_, export_, sample_;
  std::vector<double> frame_ms_;
  int64_t gl_errors_ = 0;
  std::map<std::string, int> done_;  // steps done, by name
  std::vector<std::string> failures_;
  std::vector<SoakSample> samples_;
};

}  // namespace ks::desktop
