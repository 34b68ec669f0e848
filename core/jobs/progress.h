#pragma once
// Progress and cancellation of long jobs: plain atomic counters that worker threads bump and a
// UI (or a terminal progress bar) polls. Nothing here calls back into the reader.

#include <atomic>
#include <cstdint>

namespace ks {

/// Done/total counters of one stage of a job (for example "posture": tiles done of tiles total).
/// Workers only add to `done`; readers may poll from any thread at any time.
struct StageProgress {
  /// Work items finished so far.
  std::atomic<int64_t> done{0};
  /// Work items in the stage; 0 until the stage has started.
  std::atomic<int64_t> total{0};

  /// Starts (or restarts) the stage with `item_count` items, none done.
  void start(int64_t item_count);
  /// Records `count` more finished items.
  void advance(int64_t count = 1) { done.fetch_add(count, std::memory_order_relaxed); }
  /// Fraction done in [0, 1]; 0 before the stage starts.
  double fraction() const;
};

/// A request to stop, set by a reader (UI, signal handler) and checked by a job between work
/// items. A job that sees it returns promptly and reports itself cancelled; it never hands back
/// partial results as if they were complete.
class CancelFlag {
 public:
  /// Asks every job watching this flag to stop at its next check.
  void request() { requested_.store(true, std::memory_order_relaxed); }
  /// Clears the request so the flag can watch a new job.
  void reset() { requested_.store(false, std::memory_order_relaxed); }
  /// True once request() was called (and not reset since).
  bool requested() const { return requested_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> requested_{false};
};

/// True when `flag` exists and a stop was requested; jobs take an optional flag.
inline bool cancel_requested(const CancelFlag* flag) {
  return flag != nullptr && flag->requested();
}

}  // namespace ks
