#include "app/desktop/analysis_job.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "app/desktop/analysis_cache_location.h"

namespace ks::desktop {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The part of a fresh analysis the program keeps: the same as what a saved one holds, so the
// two look alike to readers. The loaded motions are not kept (the library has its own).
CachedAnalysis keep(LibraryAnalysis&& analysis, AnalysisRecipe recipe, uint64_t key) {
  CachedAnalysis kept;
  kept.key = key;
  kept.recipe = std::move(recipe);
  kept.clips = std::move(analysis.clips);
  kept.candidates = std::move(analysis.candidates);
  kept.style_stats = std::move(analysis.style_stats);
  kept.distance_min = analysis.distance_min;
  kept.distance_max = analysis.distance_max;
  kept.window_pairs = analysis.window_pairs;
  kept.warnings = std::move(analysis.warnings);
  return kept;
}

}  // namespace

// One run: its request, the counters the UI reads, and what the worker hands back. The worker
// writes `outcome` fields and then sets `ended`; the UI thread reads them only after that.
struct AnalysisJob::Run {
  AnalysisRequest request;
  AnalysisProgress progress;
  CancelFlag cancel;
  std::atomic<AnalysisStep> step{AnalysisStep::checking_cache};
  Clock::time_point started = Clock::now();

  std::unique_ptr<CachedAnalysis> analysis;
  std::optional<AnalysisTimings> timings;
  bool from_cache = false;
  bool cancelled = false;
  std::string cache_file;
  std::string error;
  std::string cache_note;
  double seconds = 0.0;

  std::mutex mutex;
  std::condition_variable ended_signal;
  std::atomic<bool> ended{false};
  std::thread thread;
};

AnalysisJob::AnalysisJob() = default;

AnalysisJob::~AnalysisJob() {
  cancel();
  for (auto& run : retired_) run->thread.join();
  if (current_) current_->thread.join();
}

void AnalysisJob::start(AnalysisRequest request) {
  if (current_) {
    current_->cancel.request();
    retired_.push_back(std::move(current_));
  }
  if (request.inputs != result_inputs_) {
    result_.reset();  // it describes another library
    timings_.reset();
    from_cache_ = false;
  }
  current_ = std::make_unique<Run>();
  current_->request = std::move(request);
  state_ = AnalysisState::running;
  ++run_number_;
  Run* run = current_.get();
  current_->thread = std::thread([run] { work(*run); });
}

void AnalysisJob::cancel() {
  if (current_) current_->cancel.request();
}

bool AnalysisJob::poll() {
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
  last_seconds_ = run.seconds;
  cache_file_ = std::move(run.cache_file);
  cache_note_ = std::move(run.cache_note);
  message_.clear();
  if (run.analysis) {
    result_ = std::shared_ptr<const CachedAnalysis>(std::move(run.analysis));
    result_inputs_ = run.request.inputs;
    from_cache_ = run.from_cache;
    timings_ = run.timings;
    state_ = AnalysisState::finished;
  } else if (run.cancelled) {
    state_ = AnalysisState::cancelled;
  } else {
    message_ = std::move(run.error);
    state_ = AnalysisState::failed;
  }
  current_.reset();
  return true;
}

bool AnalysisJob::wait(double seconds) {
  if (current_) {
    std::unique_lock lock(current_->mutex);
    current_->ended_signal.wait_for(lock, std::chrono::duration<double>(seconds), [this] {
      return current_->ended.load(std::memory_order_acquire);
    });
  }
  poll();
  return state_ != AnalysisState::running;
}

AnalysisStep AnalysisJob::step() const {
  return current_ ? current_->step.load(std::memory_order_relaxed) : AnalysisStep::analysing;
}

const AnalysisProgress& AnalysisJob::progress() const {
  static const AnalysisProgress nothing_yet;
  return current_ ? current_->progress : nothing_yet;
}

double AnalysisJob::elapsed_seconds() const {
  return current_ ? seconds_since(current_->started) : last_seconds_;
}

void AnalysisJob::work(Run& run) {
  const AnalysisRequest& request = run.request;
  try {
    // The key (of the files' contents and the parameters) names the saved file.
    LibraryAnalysisOptions options = request.options;
    AnalysisRecipe recipe = make_recipe(request.inputs, options);
    const bool saving = !request.cache_folder.empty();
    const uint64_t key = saving ? analysis_key(recipe) : 0;
    if (saving) run.cache_file = analysis_cache_file(request.cache_folder, key);
    std::error_code ec;
    if (saving && request.use_cache && std::filesystem::exists(run.cache_file, ec)) {
      Result<CachedAnalysis> cached = load_analysis(run.cache_file);
      if (cached && cached->key == key) {
        run.analysis = std::make_unique<CachedAnalysis>(std::move(cached).value());
        run.from_cache = true;
      } else {
        const std::string why = cached ? run.cache_file + ": made from other files or settings"
                                       : cached.error().message;
        run.cache_note = "The saved analysis could not be used (" + why + "); it was made again.";
      }
    }
    if (!run.analysis && !run.cancel.requested()) {
      run.step.store(AnalysisStep::analysing, std::memory_order_relaxed);
      options.progress = &run.progress;
      options.cancel = &run.cancel;
      Result<LibraryAnalysis> analysed = analyze_library(request.inputs, options);
      if (analysed) {
        run.timings = analysed->seconds;
        if (saving) {
          run.step.store(AnalysisStep::saving, std::memory_order_relaxed);
          std::filesystem::create_directories(request.cache_folder, ec);
          const Status saved = save_analysis(run.cache_file, *analysed, recipe, key);
          if (!saved) {
            run.cache_file.clear();
            run.cache_note =
                "The analysis could not be saved for next time: " + saved.error().message;
          }
        }
        run.analysis = std::make_unique<CachedAnalysis>(
            keep(std::move(analysed).value(), std::move(recipe), key));
      } else {
        run.error = analysed.error().message;
      }
    }
  } catch (const std::exception& e) {
    // The analysis reports bad input as values; this is for running out of memory.
    run.analysis.reset();
    run.error = std::string("the analysis stopped: ") + e.what();
  }
  run.cancelled = !run.analysis && run.cancel.requested();
  if (!run.analysis) run.cache_file.clear();  // nothing was loaded or written
  run.seconds = seconds_since(run.started);
  {
    std::lock_guard lock(run.mutex);
    run.ended.store(true, std::memory_order_release);
  }
  run.ended_signal.notify_all();
}

}  // namespace ks::desktop
