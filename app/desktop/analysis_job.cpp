#include "app/desktop/analysis_job.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <utility>

#include "app/desktop/analysis_cache_location.h"
#include "core/base/atomic_file.h"
#include "core/base/escaped_exception.h"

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

struct AnalysisJob::Notes {
  AnalysisProgress progress;
  std::atomic<AnalysisStep> step{AnalysisStep::checking_cache};
  Clock::time_point started = Clock::now();
  std::string cache_file;
  std::string cache_note;
  double seconds = 0.0;
};

namespace {

// Loads the saved analysis `file` when it is of `key`; otherwise says in `note` why not.
std::unique_ptr<CachedAnalysis> load_saved(const std::string& file, uint64_t key,
                                           std::string& note) {
  Result<CachedAnalysis> cached = load_analysis(file);
  if (cached && cached->key == key) {
    remove_abandoned_temporaries(file);  // of saves killed midway; the next save is far off
    return std::make_unique<CachedAnalysis>(std::move(cached).value());
  }
  const std::string why =
      cached ? file + ": made from other files or settings" : cached.error().message;
  note = "The saved analysis could not be used (" + why + "); it was made again.";
  return nullptr;
}

}  // namespace

AnalysisJob::AnalysisJob() = default;

AnalysisJob::~AnalysisJob() = default;

void AnalysisJob::start(AnalysisRequest request) {
  if (request.inputs != result_inputs_) {
    result_.reset();  // it describes another library
    timings_.reset();
    from_cache_ = false;
  }
  ++run_number_;
  notes_ = std::make_shared<Notes>();
  taken_over_ = false;
  runs_.start(
      [request = std::move(request), notes = notes_](StageProgress&, const CancelFlag& cancel) {
        return work(request, *notes, cancel);
      });
}

RunOutcome<AnalysisJob::Found> AnalysisJob::work(const AnalysisRequest& request, Notes& notes,
                                                 const CancelFlag& cancel) {
  Found found;
  found.inputs = request.inputs;
  std::unique_ptr<CachedAnalysis> analysis;
  std::string error;
  try {
    // The key (of the files' contents and the parameters) names the saved file.
    LibraryAnalysisOptions options = request.options;
    AnalysisRecipe recipe = make_recipe(request.inputs, options);
    const bool saving = !request.cache_folder.empty();
    const uint64_t key = saving ? analysis_key(recipe) : 0;
    if (saving) notes.cache_file = analysis_cache_file(request.cache_folder, key);
    std::error_code ec;
    if (saving && request.use_cache && std::filesystem::exists(notes.cache_file, ec)) {
      analysis = load_saved(notes.cache_file, key, notes.cache_note);
      found.from_cache = analysis != nullptr;
    }
    if (!analysis && !cancel.requested()) {
      notes.step.store(AnalysisStep::analysing, std::memory_order_relaxed);
      options.progress = &notes.progress;
      options.cancel = &cancel;
      Result<LibraryAnalysis> analysed = analyze_library(request.inputs, options);
      if (analysed) {
        found.timings = analysed->seconds;
        if (saving) {
          notes.step.store(AnalysisStep::saving, std::memory_order_relaxed);
          std::filesystem::create_directories(request.cache_folder, ec);
          const Status saved = save_analysis(notes.cache_file, *analysed, recipe, key);
          if (!saved) {
            notes.cache_file.clear();
            notes.cache_note =
                "The analysis could not be saved for next time: " + saved.error().message;
          }
        }
        analysis = std::make_unique<CachedAnalysis>(
            keep(std::move(analysed).value(), std::move(recipe), key));
      } else {
        error = analysed.error().message;
      }
    }
  } catch (...) {
    // The analysis reports bad input as values; this is for running out of memory.
    analysis.reset();
    error = "the analysis stopped: " + escaped_exception_message();
  }
  if (!analysis) notes.cache_file.clear();  // nothing was loaded or written
  notes.seconds = seconds_since(notes.started);
  if (analysis) {
    found.analysis = std::move(analysis);
    return Result<Found>(std::move(found));
  }
  if (cancel.requested()) return std::nullopt;
  return Result<Found>(Error{error});
}

void AnalysisJob::cancel() {
  runs_.cancel();
}

void AnalysisJob::forget() {
  runs_.cancel();
  taken_over_ = true;  // whatever the cancelled run ends with is not taken over
  result_.reset();
  result_inputs_.clear();
  from_cache_ = false;
  timings_.reset();
  cache_file_.clear();
  cache_note_.clear();
}

bool AnalysisJob::take_over() {
  if (taken_over_ || runs_.state() == AnalysisState::running) return false;
  taken_over_ = true;
  last_seconds_ = notes_->seconds;
  cache_file_ = std::move(notes_->cache_file);
  cache_note_ = std::move(notes_->cache_note);
  if (runs_.state() == AnalysisState::finished) {
    Found& found = *runs_.result();
    result_ = std::move(found.analysis);  // the job alone decides when it is let go
    result_inputs_ = std::move(found.inputs);
    from_cache_ = found.from_cache;
    timings_ = found.timings;
  }
  return true;
}

bool AnalysisJob::poll() {
  runs_.poll();
  return take_over();
}

bool AnalysisJob::wait(double seconds) {
  const bool ended = runs_.wait(seconds);
  take_over();
  return ended;
}

AnalysisStep AnalysisJob::step() const {
  return runs_.state() == AnalysisState::running ? notes_->step.load(std::memory_order_relaxed)
                                                 : AnalysisStep::analysing;
}

const AnalysisProgress& AnalysisJob::progress() const {
  static const AnalysisProgress nothing_yet;
  return runs_.state() == AnalysisState::running ? notes_->progress : nothing_yet;
}

double AnalysisJob::elapsed_seconds() const {
  return runs_.state() == AnalysisState::running ? seconds_since(notes_->started) : last_seconds_;
}

}  // namespace ks::desktop
