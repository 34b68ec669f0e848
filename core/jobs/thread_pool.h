#pragma once
// The program's worker threads. Work is split into items (tiles); parallel_for hands the items
// out in increasing order to a fixed set of threads and returns when all ran or a cancel was
// seen. Callers that need results independent of the thread count write one result slot per
// item and merge the slots in item order afterwards (the pool never reduces anything itself).

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/jobs/progress.h"

namespace ks {

/// The body of a parallel loop: called once per item with the item index and the index of the
/// worker running it (in [0, thread_count), so callers can keep per-worker scratch memory).
using ParallelBody = std::function<void(int64_t item, int worker)>;

/// A fixed set of worker threads. The calling thread of parallel_for works too, so a pool of
/// one thread runs everything on the caller and starts no thread at all.
class ThreadPool {
 public:
  /// Creates a pool of `thread_count` threads; 0 or less means one per hardware thread.
  explicit ThreadPool(int thread_count = 0);
  /// Stops and joins the worker threads (after the running loop, if any, has finished).
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Number of threads that run items, the caller included (at least 1).
  int thread_count() const { return thread_count_; }

  /// Runs body(item, worker) for every item in [0, item_count), items handed out in increasing
  /// order. `cancel` is checked before each item: once it is set no new item starts and the call
  /// returns false as soon as the running items end. `progress`, when given, is started with
  /// item_count and advanced after every finished item. Returns true when every item ran.
  /// An exception thrown by the body stops the loop and is rethrown here. One loop runs at a
  /// time per pool; a second caller waits. Called from inside a body of the same pool, it runs
  /// the inner loop serially on the calling thread with the caller's worker index (nested
  /// parallelism is not supported); a body may run loops on another pool.
  bool parallel_for(int64_t item_count, const ParallelBody& body,
                    const CancelFlag* cancel = nullptr, StageProgress* progress = nullptr);

 private:
  struct Loop;
  void worker_main(int worker);
  void run_items(Loop& loop, int worker);

  int thread_count_ = 1;
  std::vector<std::thread> threads_;
  std::mutex loop_mutex_;  // serialises callers of parallel_for
  std::mutex state_mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  Loop* loop_ = nullptr;
  uint64_t generation_ = 0;
  int busy_workers_ = 0;
  bool stopping_ = false;
};

/// Number of hardware threads (at least 1).
int hardware_thread_count();

/// The one pool the program shares; created on first use with configure_shared_thread_pool's
/// size, or one thread per hardware thread.
ThreadPool& shared_thread_pool();

/// Sets the size of the shared pool (0 = hardware threads), replacing it if it exists. Call it
/// at start-up (for example for a --threads option), never while a loop runs on the pool.
void configure_shared_thread_pool(int thread_count);

}  // namespace ks
