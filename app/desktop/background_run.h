#pragma once
// One piece of work at a time on a background thread, owned by the UI thread: the plumbing the
// desktop jobs (evaluation, similarity map) share. start() hands a work function its own thread,
// progress counters and cancel flag; a run still going is cancelled and retired, never waited
// for. poll() joins retired runs that have ended and takes over the outcome of the current one,
// so the window never blocks. The destructor cancels every run and joins its thread.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/base/escaped_exception.h"
#include "core/base/result.h"
#include "core/jobs/progress.h"

namespace ks::desktop {

/// Where a BackgroundRun is; a job may use its own enum with the same five names instead.
enum class RunState {
  /// Nothing was started yet.
  idle,
  /// A run is working.
  running,
  /// The last run produced a value (see BackgroundRun::result).
  finished,
  /// The last run failed (see BackgroundRun::message).
  failed,
  /// The last run was cancelled before it finished.
  cancelled,
};

/// What a work function hands back: a value or the Error of a failed run, or nothing when the
/// run stopped because it was cancelled.
template <class R>
using RunOutcome = std::optional<Result<R>>;

/// Runs of a work function producing R, one current at a time. `State` is RunState or an enum
/// with the same enumerators. Every member is called from the UI thread.
template <class R, class State = RunState>
class BackgroundRun {
 public:
  /// The work of one run, called on its own thread with the run's progress and cancel flag. It
  /// should check the flag between work items; an exception it throws becomes the run's error.
  using Work = std::function<RunOutcome<R>(StageProgress& progress, const CancelFlag& cancel)>;

  /// Nothing started, no value.
  BackgroundRun() = default;
  /// Cancels every run and waits for its thread.
  ~BackgroundRun() {
    cancel();
    for (auto& run : retired_) run->thread.join();
    if (current_) current_->thread.join();
  }
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;

  /// Starts a run of `work`; a run still going is cancelled and left to end on its own (poll()
  /// joins it), so this never waits. The last value stays until a new one is ready.
  void start(Work work) {
    if (current_) {
      current_->cancel.request();
      retired_.push_back(std::move(current_));
    }
    current_ = std::make_unique<Run>();
    current_->work = std::move(work);
    state_ = State::running;
    Run* run = current_.get();
    current_->thread = std::thread([run] { execute(*run); });
  }

  /// Asks the current run, if any, to stop. Never waits.
  void cancel() {
    if (current_) current_->cancel.request();
  }

  /// True while a run, current or cancelled, may still be working.
  bool busy() const { return current_ != nullptr || !retired_.empty(); }

  /// Cancels every run and waits for its thread; the current run's outcome is dropped. For
  /// when what the runs read is about to go away.
  void finish() {
    cancel();
    for (auto& run : retired_) run->thread.join();
    retired_.clear();
    if (current_) {
      current_->thread.join();
      current_.reset();
      state_ = State::cancelled;
    }
  }

  /// Joins runs that have ended and takes over the outcome of the current one. Call it every
  /// frame. Returns true when the state changed because a run ended.
  bool poll() {
    for (size_t i = 0; i < retired_.size();) {
      if (retired_[i]->ended.load(std::memory_order_acquire)) {
        retired_[i]->thread.join();
        retired_.erase(retired_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
    if (!current_ || !current_->ended.load(std::memory_order_acquire)) return false;
    Run& run = *current_;
    run.thread.join();
    message_.clear();
    if (run.value) {
      value_ = std::move(run.value);
      state_ = State::finished;
    } else if (run.cancelled) {
      state_ = State::cancelled;
    } else {
      message_ = std::move(run.error);
      state_ = State::failed;
    }
    current_.reset();
    return true;
  }

  /// Waits up to `seconds` for the current run to end, then polls. Returns true when no run is
  /// going any more. For tests and the screenshot mode; the interactive UI never waits.
  bool wait(double seconds) {
    if (current_) {
      std::unique_lock lock(current_->mutex);
      current_->ended_signal.wait_for(lock, std::chrono::duration<double>(seconds), [this] {
        return current_->ended.load(std::memory_order_acquire);
      });
    }
    poll();
    return state_ != State::running;
  }

  /// Where the runs are.
  State state() const { return state_; }
  /// Fraction of the current run done, in [0, 1] (0 when none runs).
  double progress() const { return current_ ? current_->progress.fraction() : 0.0; }
  /// The value of the last finished run, or nullptr.
  const R* result() const { return value_.get(); }
  /// The value of the last finished run, to update in place (e.g. new weights), or nullptr.
  R* result() { return value_.get(); }
  /// Why the last run failed (empty otherwise).
  const std::string& message() const { return message_; }

 private:
  // One run: its work, the counters the UI reads, and what the worker hands back. The worker
  // writes the outcome fields and then sets `ended`; the UI thread reads them only after that.
  struct Run {
    Work work;
    StageProgress progress;
    CancelFlag cancel;
    std::unique_ptr<R> value;
    bool cancelled = false;
    std::string error;
    std::mutex mutex;
    std::condition_variable ended_signal;
    std::atomic<bool> ended{false};
    std::thread thread;
  };

  static void execute(Run& run) {
    try {
      RunOutcome<R> outcome = run.work(run.progress, run.cancel);
      if (!outcome) {
        run.cancelled = true;
      } else if (!*outcome) {
        run.error = outcome->error().message;
      } else {
        run.value = std::make_unique<R>(std::move(*outcome).value());
      }
    } catch (...) {
      run.error = escaped_exception_message();  // never past the thread, which would abort
    }
    {
      std::lock_guard lock(run.mutex);
      run.ended.store(true, std::memory_order_release);
    }
    run.ended_signal.notify_all();
  }

  std::unique_ptr<Run> current_;
  std::vector<std::unique_ptr<Run>> retired_;  // cancelled, their threads not yet joined
  State state_ = State::idle;
  std::unique_ptr<R> value_;
  std::string message_;
};

}  // namespace ks::desktop
