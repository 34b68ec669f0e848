// BackgroundRun, the desktop jobs' shared plumbing: a run hands back its value, a cancelled run
// reports itself cancelled, a new start retires the run still going without waiting for it,
// wait gives up after its time, and an exception thrown by the work becomes the error message.

#include "app/desktop/background_run.h"

#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <new>
#include <stdexcept>
#include <thread>

using namespace ks;
using namespace ks::desktop;

namespace {

// Work that counts to `total` and then returns it, stopping early when cancelled; it waits at
// the start until `gate` opens, so a test decides when it may end.
BackgroundRun<int>::Work counting(int total, const std::atomic<bool>* gate = nullptr) {
  return [total, gate](StageProgress& progress, const CancelFlag& cancel) -> RunOutcome<int> {
    progress.start(total);
    while (gate && !gate->load() && !cancel.requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    for (int i = 0; i < total; ++i) {
      if (cancel.requested()) return std::nullopt;
      progress.advance();
    }
    return total;
  };
}

}  // namespace

TEST_CASE("a run hands back its value and a failed one its error") {
  BackgroundRun<int> runs;
  CHECK(runs.state() == RunState::idle);
  CHECK(runs.result() == nullptr);
  CHECK_FALSE(runs.poll());
  CHECK(runs.wait(0.0));

  runs.start(counting(5));
  CHECK(runs.state() == RunState::running);
  REQUIRE(runs.wait(30.0));
  CHECK(runs.state() == RunState::finished);
  REQUIRE(runs.result() != nullptr);
  CHECK(*runs.result() == 5);
  CHECK(runs.message().empty());
  CHECK(runs.progress() == 0.0);

  runs.start(
      [](StageProgress&, const CancelFlag&) -> RunOutcome<int> { return Error{"no clips"}; });
  REQUIRE(runs.wait(30.0));
  CHECK(runs.state() == RunState::failed);
  CHECK(runs.message() == "no clips");
  REQUIRE(runs.result() != nullptr);  // the last value stays
  CHECK(*runs.result() == 5);
}

TEST_CASE("an exception thrown by the work becomes the error message") {
  BackgroundRun<int> runs;
  runs.start([](StageProgress&, const CancelFlag&) -> RunOutcome<int> {
    throw std::runtime_error("out of memory for the map");
  });
  REQUIRE(runs.wait(30.0));
  CHECK(runs.state() == RunState::failed);
  CHECK(runs.message() == "out of memory for the map");
  CHECK(runs.result() == nullptr);
}

TEST_CASE("an exception that is no std::exception fails the run instead of aborting") {
  BackgroundRun<int> runs;
  runs.start([](StageProgress&, const CancelFlag&) -> RunOutcome<int> { throw 42; });
  REQUIRE(runs.wait(30.0));
  CHECK(runs.state() == RunState::failed);
  CHECK(runs.message() == "an unknown exception");
  runs.start([](StageProgress&, const CancelFlag&) -> RunOutcome<int> { throw std::bad_alloc(); });
  REQUIRE(runs.wait(30.0));
  CHECK(runs.message() == "out of memory");
}

TEST_CASE("cancel stops the run, which reports itself cancelled") {
  BackgroundRun<int> runs;
  const std::atomic<bool> closed{false};
  runs.start(counting(3, &closed));
  CHECK_FALSE(runs.wait(0.01));  // the gate is closed: wait gives up, still running
  CHECK(runs.state() == RunState::running);
  runs.cancel();
  REQUIRE(runs.wait(30.0));
  CHECK(runs.state() == RunState::cancelled);
  CHECK(runs.message().empty());
  CHECK(runs.result() == nullptr);
}

TEST_CASE("a new start retires the run still going and takes the new one's outcome") {
  BackgroundRun<int> runs;
  const std::atomic<bool> closed{false};
  runs.start(counting(7, &closed));
  runs.start(counting(4));  // does not wait for the first, which is cancelled
  REQUIRE(runs.wait(30.0));
  CHECK(runs.state() == RunState::finished);
  REQUIRE(runs.result() != nullptr);
  CHECK(*runs.result() == 4);
}

TEST_CASE("the destructor cancels and joins a run that would never end on its own") {
  const std::atomic<bool> closed{false};
  {
    BackgroundRun<int> runs;
    runs.start(counting(2, &closed));
    runs.start(counting(2, &closed));
  }
  // Reached only when both threads were joined: a joinable std::thread would terminate.
  CHECK_FALSE(closed.load());
}
