#include "app/desktop/evaluation_job.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "core/eval/label_distance.h"
#include "core/eval/style_labels.h"
#include "core/motion/canonical_motion.h"
#include "core/synthesis/style_guide.h"

namespace ks::desktop {
namespace {

// One spelling per file, so "./a.bvh" and "/abs/a.bvh" name the same clip.
std::string file_key(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::path(path).lexically_normal().string() : p.string();
}

}  // namespace

Result<EvaluationRequest> make_evaluation_request(std::shared_ptr<const CachedAnalysis> analysis,
                                                  std::span<const LoadedClip> clips,
                                                  std::span<const std::string> paths) {
  if (!analysis) return Error{"there is no analysed library to evaluate yet"};
  std::vector<std::string> keys;
  for (size_t i = 0; i < clips.size() && i < paths.size(); ++i) keys.push_back(file_key(paths[i]));
  EvaluationRequest r;
  for (const LibraryClip& analysed : analysis->clips) {
    const std::string key = file_key(analysed.path);
    std::optional<size_t> found;
    for (size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == key) {
        found = i;
        break;
      }
    }
    if (!found) return Error{"the analysed clip " + analysed.path + " is not loaded"};
    const LoadedClip& loaded = clips[*found];
    if (loaded.clip.frame_count != analysed.frames) {
      return Error{"the analysed clip " + analysed.path + " has " +
                   std::to_string(analysed.frames) + " frames but was loaded with " +
                   std::to_string(loaded.clip.frame_count) + "; analyse the library again"};
    }
    r.clips.push_back(loaded);
  }
  r.analysis = std::move(analysis);
  return r;
}

Result<std::vector<std::string>> clip_label_names(const std::string& label_rule,
                                                  std::span<const std::string> clip_paths) {
  Result<LabelRule> rule = parse_label_spec(label_rule);
  if (!rule) return rule.error();
  Result<ClipLabels> labels =
      label_clips(*rule, std::vector<std::string>(clip_paths.begin(), clip_paths.end()));
  if (!labels) return labels.error();
  std::vector<std::string> names;
  for (int32_t l : labels->clip_label) names.push_back(l >= 0 ? labels->names[l] : std::string());
  return names;
}

Result<EvaluationResult> evaluate(const EvaluationRequest& request, StageProgress* progress,
                                  const CancelFlag* cancel) {
  if (!request.analysis) return Error{"there is no analysed library to evaluate yet"};
  const CachedAnalysis& a = *request.analysis;
  if (request.clips.size() != a.clips.size()) {
    return Error{"the loaded clips do not match the analysed library"};
  }
  if (request.runs < 1 || request.runs > 1000) return Error{"runs must be from 1 to 1000"};
  if (request.transitions < 1 || request.transitions > 1000000) {
    return Error{"transitions must be from 1 to 1000000"};
  }
  if (request.label_rule.empty()) {
    return Error{"labels: give a rule (regex:PATTERN) or a file,label CSV"};
  }
  Result<LabelRule> rule = parse_label_spec(request.label_rule);
  if (!rule) return rule.error();
  std::optional<LabelDistances> table;
  if (!request.distances_path.empty()) {
    Result<LabelDistances> t = read_label_distances(request.distances_path);
    if (!t) return t.error();
    table = std::move(*t);
  }
  std::vector<std::string> paths;
  std::vector<int32_t> frame_counts;
  for (const LibraryClip& c : a.clips) {
    paths.push_back(c.path);
    frame_counts.push_back(c.frames);
  }
  Result<ClipLabels> labels = label_clips(*rule, paths);
  if (!labels) return labels.error();
  if (labels->names.empty()) {
    return Error{"labels: '" + request.label_rule + "' gives no clip of the library a label"};
  }
  if (!table) table = unit_label_distances(labels->names);
  Result<LabelCosts> costs = make_label_costs(*labels, *table, a.clips.size());
  if (!costs) return costs.error();

  std::vector<CanonicalMotion> canonical;
  canonical.reserve(request.clips.size());
  for (const LoadedClip& c : request.clips) canonical.push_back(canonical_motion(c.clip, c.map));
  if (cancel_requested(cancel)) return Error{"cancelled"};
  Result<StyleGuide> guide =
      make_style_guide(canonical, a.style_stats, a.distance_min, a.distance_max);
  if (!guide) return guide.error();

  EvaluationInput in;
  in.candidates = &a.candidates;
  in.frame_counts = frame_counts;
  in.canonical = canonical;
  in.guide = &*guide;
  in.costs = &*costs;
  in.params = request.params;
  in.policy.kind = request.policy;
  in.runs = request.runs;
  in.transitions = request.transitions;
  in.seed = request.seed;
  in.pool = request.pool;
  in.progress = progress;
  in.cancel = cancel;
  in.library_name = "library";
  Result<Evaluation> ev = run_evaluation(in);
  if (!ev) return ev.error();
  if (ev->cancelled) return Error{"cancelled"};

  return evaluation_figures(*ev, *labels, *costs, *table, request.runs, request.transitions);
}

// One run: its request, the counters the UI reads, and what the worker hands back. The worker
// writes the outcome fields and then sets `ended`; the UI thread reads them only after that.
struct EvaluationJob::Run {
  EvaluationRequest request;
  StageProgress progress;
  CancelFlag cancel;
  std::unique_ptr<EvaluationResult> result;
  bool cancelled = false;
  std::string error;
  std::mutex mutex;
  std::condition_variable ended_signal;
  std::atomic<bool> ended{false};
  std::thread thread;
};

EvaluationJob::EvaluationJob() = default;

EvaluationJob::~EvaluationJob() {
  cancel();
  for (auto& run : retired_) run->thread.join();
  if (current_) current_->thread.join();
}

void EvaluationJob::start(EvaluationRequest request) {
  if (current_) {
    current_->cancel.request();
    retired_.push_back(std::move(current_));
  }
  current_ = std::make_unique<Run>();
  current_->request = std::move(request);
  state_ = EvaluationJobState::running;
  Run* run = current_.get();
  current_->thread = std::thread([run] { work(*run); });
}

void EvaluationJob::cancel() {
  if (current_) current_->cancel.request();
}

bool EvaluationJob::poll() {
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
  if (run.result) {
    result_ = std::move(run.result);
    state_ = EvaluationJobState::finished;
  } else if (run.cancelled) {
    state_ = EvaluationJobState::cancelled;
  } else {
    message_ = std::move(run.error);
    state_ = EvaluationJobState::failed;
  }
  current_.reset();
  return true;
}

bool EvaluationJob::wait(double seconds) {
  if (current_) {
    std::unique_lock lock(current_->mutex);
    current_->ended_signal.wait_for(lock, std::chrono::duration<double>(seconds), [this] {
      return current_->ended.load(std::memory_order_acquire);
    });
  }
  poll();
  return state_ != EvaluationJobState::running;
}

double EvaluationJob::progress() const {
  return current_ ? current_->progress.fraction() : 0.0;
}

void EvaluationJob::work(Run& run) {
  try {
    Result<EvaluationResult> r = evaluate(run.request, &run.progress, &run.cancel);
    if (run.cancel.requested()) {
      run.cancelled = true;
    } else if (!r) {
      run.error = r.error().message;
    } else {
      run.result = std::make_unique<EvaluationResult>(std::move(r).value());
    }
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  {
    std::lock_guard lock(run.mutex);
    run.ended.store(true, std::memory_order_release);
  }
  run.ended_signal.notify_all();
}

}  // namespace ks::desktop
