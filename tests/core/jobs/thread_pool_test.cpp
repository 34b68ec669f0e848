// Tests of core/jobs/thread_pool: every item runs once, cancel stops between items, exceptions
// and nested loops behave, results merged per item do not depend on the thread count.

#include "core/jobs/thread_pool.h"

#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

TEST_CASE("thread pool treats empty and negative loops and bad sizes as no work") {
  ks::ThreadPool pool(0);  // 0 means one thread per hardware thread
  CHECK(pool.thread_count() == ks::hardware_thread_count());
  ks::ThreadPool negative(-3);
  CHECK(negative.thread_count() == ks::hardware_thread_count());
  int calls = 0;
  ks::StageProgress progress;
  CHECK(pool.parallel_for(
      0, [&](int64_t, int) { ++calls; }, nullptr, &progress));
  CHECK(pool.parallel_for(-7, [&](int64_t, int) { ++calls; }));
  CHECK(calls == 0);
  CHECK(progress.total.load() == 0);
}

TEST_CASE("thread pool runs every item exactly once on valid workers") {
  for (int threads : {1, 2, 3, 8}) {
    ks::ThreadPool pool(threads);
    CHECK(pool.thread_count() == threads);
    const int64_t n = 10007;
    std::vector<std::atomic<int>> hits(n);
    std::atomic<bool> bad_worker{false};
    ks::StageProgress progress;
    const bool done = pool.parallel_for(
        n,
        [&](int64_t item, int worker) {
          hits[item].fetch_add(1);
          if (worker < 0 || worker >= threads) bad_worker = true;
        },
        nullptr, &progress);
    CHECK(done);
    CHECK_FALSE(bad_worker.load());
    int64_t wrong = 0;
    for (auto& h : hits) wrong += h.load() != 1;
    CHECK(wrong == 0);
    CHECK(progress.done.load() == n);
    CHECK(progress.total.load() == n);
  }
}

TEST_CASE("per-item results merged in item order are identical for any thread count") {
  auto run = [](int threads) {
    ks::ThreadPool pool(threads);
    std::vector<double> slots(5000);
    REQUIRE(pool.parallel_for(static_cast<int64_t>(slots.size()), [&](int64_t i, int) {
      double s = 0.0;
      for (int k = 1; k <= 200; ++k) s += 1.0 / (static_cast<double>(i) * 200.0 + k);
      slots[static_cast<size_t>(i)] = s;
    }));
    return std::accumulate(slots.begin(), slots.end(), 0.0);  // merged in item order
  };
  const double one = run(1);
  CHECK(run(2) == one);
  CHECK(run(5) == one);
}

TEST_CASE("thread pool stops between items when cancelled") {
  SUBCASE("cancelled before the loop: no item runs") {
    ks::ThreadPool pool(2);
    ks::CancelFlag cancel;
    cancel.request();
    std::atomic<int> calls{0};
    CHECK_FALSE(pool.parallel_for(
        100, [&](int64_t, int) { ++calls; }, &cancel));
    CHECK(calls.load() == 0);
  }
  SUBCASE("cancelled by an item: the rest does not start") {
    for (int threads : {1, 2}) {
      ks::ThreadPool pool(threads);
      ks::CancelFlag cancel;
      std::atomic<int> calls{0};
      const bool done = pool.parallel_for(
          100000,
          [&](int64_t item, int) {
            ++calls;
            if (item == 10) cancel.request();
          },
          &cancel);
      CHECK_FALSE(done);
      // At most the items already claimed by the other threads still finish.
      CHECK(calls.load() <= 11 + threads);
    }
  }
  SUBCASE("a pool is reusable after a cancelled loop") {
    ks::ThreadPool pool(2);
    ks::CancelFlag cancel;
    cancel.request();
    CHECK_FALSE(pool.parallel_for(
        10, [](int64_t, int) {}, &cancel));
    cancel.reset();
    std::atomic<int> calls{0};
    CHECK(pool.parallel_for(
        10, [&](int64_t, int) { ++calls; }, &cancel));
    CHECK(calls.load() == 10);
  }
}

TEST_CASE("an exception in an item stops the loop and reaches the caller") {
  for (int threads : {1, 2}) {
    ks::ThreadPool pool(threads);
    std::atomic<int> calls{0};
    CHECK_THROWS_AS(pool.parallel_for(100000,
                                      [&](int64_t item, int) {
                                        ++calls;
                                        if (item == 3) throw std::runtime_error("item 3");
                                      }),
                    std::runtime_error);
    CHECK(calls.load() < 100000);
    std::atomic<int> again{0};
    CHECK(pool.parallel_for(50, [&](int64_t, int) { ++again; }));
    CHECK(again.load() == 50);
  }
}

TEST_CASE("a loop started inside an item runs serially on that thread, as that worker") {
  ks::ThreadPool pool(2);
  std::vector<std::atomic<int>> hits(8 * 16);
  // Per-worker scratch: two workers nesting at once must never be handed the same index.
  std::atomic<int> busy[2] = {0, 0};
  std::atomic<int> shared_index{0}, wrong_worker{0};
  CHECK(pool.parallel_for(8, [&](int64_t outer, int outer_worker) {
    CHECK(pool.parallel_for(16, [&](int64_t inner, int worker) {
      wrong_worker += worker != outer_worker;
      shared_index += busy[worker].fetch_add(1) != 0;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      busy[worker].fetch_sub(1);
      hits[static_cast<size_t>(outer * 16 + inner)].fetch_add(1);
    }));
  }));
  CHECK(wrong_worker.load() == 0);
  CHECK(shared_index.load() == 0);
  int64_t wrong = 0;
  for (auto& h : hits) wrong += h.load() != 1;
  CHECK(wrong == 0);
}

TEST_CASE("an item may run a loop on another pool") {
  ks::ThreadPool outer(2), inner(2);
  std::atomic<int> hits{0};
  CHECK(outer.parallel_for(4, [&](int64_t, int) {
    CHECK(inner.parallel_for(10, [&](int64_t, int worker) {
      CHECK(worker >= 0);
      CHECK(worker < inner.thread_count());
      ++hits;
    }));
  }));
  CHECK(hits.load() == 40);
}

TEST_CASE("the shared pool is sized by configure_shared_thread_pool") {
  ks::configure_shared_thread_pool(3);
  CHECK(ks::shared_thread_pool().thread_count() == 3);
  ks::configure_shared_thread_pool(0);
  CHECK(ks::shared_thread_pool().thread_count() == ks::hardware_thread_count());
}
