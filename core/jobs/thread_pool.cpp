#include "core/jobs/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <memory>

namespace ks {

namespace {

// The pool whose items the thread is running and its worker index there, to detect nested
// parallel_for calls and give them the caller's worker index.
thread_local const ThreadPool* t_running_pool = nullptr;
thread_local int t_running_worker = 0;

}  // namespace

struct ThreadPool::Loop {
  int64_t item_count = 0;
  const ParallelBody* body = nullptr;
  const CancelFlag* cancel = nullptr;
  StageProgress* progress = nullptr;
  std::atomic<int64_t> next_item{0};
  std::atomic<int64_t> completed{0};
  std::atomic<bool> stop{false};  // set on cancel or exception: start no further item
  std::mutex error_mutex;
  std::exception_ptr error;
};

int hardware_thread_count() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ThreadPool::ThreadPool(int thread_count) {
  thread_count_ = thread_count > 0 ? thread_count : hardware_thread_count();
  threads_.reserve(static_cast<size_t>(thread_count_ - 1));
  for (int w = 1; w < thread_count_; ++w) threads_.emplace_back([this, w] { worker_main(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ThreadPool::run_items(Loop& loop, int worker) {
  const ThreadPool* outer_pool = t_running_pool;
  const int outer_worker = t_running_worker;
  t_running_pool = this;
  t_running_worker = worker;
  while (!loop.stop.load(std::memory_order_relaxed)) {
    if (cancel_requested(loop.cancel)) {
      loop.stop.store(true, std::memory_order_relaxed);
      break;
    }
    const int64_t item = loop.next_item.fetch_add(1, std::memory_order_relaxed);
    if (item >= loop.item_count) break;
    try {
      (*loop.body)(item, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(loop.error_mutex);
      if (!loop.error) loop.error = std::current_exception();
      loop.stop.store(true, std::memory_order_relaxed);
      break;
    }
    loop.completed.fetch_add(1, std::memory_order_relaxed);
    if (loop.progress != nullptr) loop.progress->advance();
  }
  t_running_pool = outer_pool;
  t_running_worker = outer_worker;
}

void ThreadPool::worker_main(int worker) {
  uint64_t seen = 0;
  for (;;) {
    Loop* loop = nullptr;
    {
      std::unique_lock<std::mutex> lock(state_mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      loop = loop_;
    }
    run_items(*loop, worker);
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      --busy_workers_;
    }
    finished_.notify_all();
  }
}

bool ThreadPool::parallel_for(int64_t item_count, const ParallelBody& body,
                              const CancelFlag* cancel, StageProgress* progress) {
  if (progress != nullptr) progress->start(std::max<int64_t>(item_count, 0));
  if (item_count <= 0) return !cancel_requested(cancel);

  Loop loop;
  loop.item_count = item_count;
  loop.body = &body;
  loop.cancel = cancel;
  loop.progress = progress;

  if (t_running_pool == this || threads_.empty()) {
    // Nested call or single-thread pool: run here, in order, as the calling worker (two
    // workers nesting at once must not share per-worker scratch).
    run_items(loop, t_running_pool == this ? t_running_worker : 0);
  } else {
    std::lock_guard<std::mutex> serial(loop_mutex_);
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      loop_ = &loop;
      busy_workers_ = static_cast<int>(threads_.size());
      ++generation_;
    }
    wake_.notify_all();
    run_items(loop, 0);
    std::unique_lock<std::mutex> lock(state_mutex_);
    finished_.wait(lock, [&] { return busy_workers_ == 0; });
    loop_ = nullptr;
  }
  if (loop.error) std::rethrow_exception(loop.error);
  return loop.completed.load() == item_count;
}

namespace {

std::mutex g_shared_pool_mutex;
std::unique_ptr<ThreadPool> g_shared_pool;
int g_shared_pool_size = 0;

}  // namespace

ThreadPool& shared_thread_pool() {
  std::lock_guard<std::mutex> lock(g_shared_pool_mutex);
  if (!g_shared_pool) g_shared_pool = std::make_unique<ThreadPool>(g_shared_pool_size);
  return *g_shared_pool;
}

void configure_shared_thread_pool(int thread_count) {
  std::lock_guard<std::mutex> lock(g_shared_pool_mutex);
  g_shared_pool_size = thread_count;
  g_shared_pool.reset();
}

}  // namespace ks
