#pragma once
// Timing one stage of a background job from the UI thread: the stage's done/total counters are
// read every frame, and from when they were first seen moving this says how long the stage has
// run and, by its pace so far, how long it still needs.

#include <cstdint>
#include <optional>

namespace ks::ui {

/// Watches one stage's counters and times it; `now` is any steady clock in seconds.
class StageTimer {
 public:
  /// Forgets everything, for a new run of the job.
  void reset() { *this = StageTimer(); }
  /// Reads the counters at time `now`. A stage starts when its total becomes positive and is
  /// over when done reaches total.
  void observe(int64_t done, int64_t total, double now);

  /// True once the stage was seen started.
  bool started() const { return started_; }
  /// True once the stage was seen over.
  bool finished() const { return finished_; }
  /// Seconds the stage has run: up to `now`, or up to when it was seen over; 0 before it
  /// started.
  double elapsed(double now) const;
  /// Seconds the stage still needs at the pace it has kept so far, or nothing while no item is
  /// done yet (there is no pace to go by); 0 once over.
  std::optional<double> remaining(double now) const;

 private:
  bool started_ = false;
  bool finished_ = false;
  double start_time_ = 0.0;
  double end_time_ = 0.0;
  int64_t done_ = 0;
  int64_t total_ = 0;
};

}  // namespace ks::ui
