#include "app/desktop/heatmap_job.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>

#include "core/analysis/lma_features.h"
#include "core/motion/canonical_motion.h"

namespace ks::desktop {
namespace {

// One spelling per file, so "./a.bvh" and "/abs/a.bvh" name the same clip.
std::string file_key(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::path(path).lexically_normal().string() : p.string();
}

Result<size_t> loaded_index(const LibraryClip& analysed, std::span<const LoadedClip> clips,
                            std::span<const std::string> paths) {
  const std::string key = file_key(analysed.path);
  for (size_t i = 0; i < clips.size() && i < paths.size(); ++i) {
    if (file_key(paths[i]) != key) continue;
    if (clips[i].clip.frame_count != analysed.frames) {
      return Error{"the analysed clip " + analysed.path + " has " +
                   std::to_string(analysed.frames) + " frames but was loaded with " +
                   std::to_string(clips[i].clip.frame_count) + "; analyse the library again"};
    }
    return i;
  }
  return Error{"the analysed clip " + analysed.path + " is not loaded"};
}

}  // namespace

Result<HeatmapRequest> make_heatmap_request(const CachedAnalysis& analysis,
                                            const CandidateTable& table,
                                            std::span<const LoadedClip> clips,
                                            std::span<const std::string> paths, int32_t clip_a,
                                            int32_t clip_b, const StyleWeights& weights) {
  const int32_t n = static_cast<int32_t>(analysis.clips.size());
  if (clip_a < 0 || clip_a >= n || clip_b < 0 || clip_b >= n) {
    return Error{"pick two clips of the analysed library"};
  }
  Result<size_t> ia = loaded_index(analysis.clips[static_cast<size_t>(clip_a)], clips, paths);
  if (!ia) return ia.error();
  Result<size_t> ib = loaded_index(analysis.clips[static_cast<size_t>(clip_b)], clips, paths);
  if (!ib) return ib.error();
  Result<std::vector<HeatmapCandidate>> candidates = pair_candidates(table, clip_a, clip_b);
  if (!candidates) return candidates.error();
  HeatmapRequest r;
  r.clip_a = clip_a;
  r.clip_b = clip_b;
  r.motion_a = clips[*ia].clip;
  r.map_a = clips[*ia].map;
  r.motion_b = clips[*ib].clip;
  r.map_b = clips[*ib].map;
  r.style_stats = analysis.style_stats;
  r.weights = weights;
  r.distance_min = analysis.distance_min;
  r.distance_max = analysis.distance_max;
  r.candidates = std::move(candidates).value();
  return r;
}

// One run: its request, the counters the UI reads, and what the worker hands back. The worker
// writes the outcome fields and then sets `ended`; the UI thread reads them only after that.
struct HeatmapJob::Run {
  HeatmapRequest request;
  StageProgress progress;
  CancelFlag cancel;
  std::unique_ptr<PairHeatmap> heatmap;
  bool cancelled = false;
  std::string error;
  std::mutex mutex;
  std::condition_variable ended_signal;
  std::atomic<bool> ended{false};
  std::thread thread;
};

HeatmapJob::HeatmapJob() = default;

HeatmapJob::~HeatmapJob() {
  cancel();
  for (auto& run : retired_) run->thread.join();
  if (current_) current_->thread.join();
}

void HeatmapJob::start(HeatmapRequest request) {
  if (current_) {
    current_->cancel.request();
    retired_.push_back(std::move(current_));
  }
  current_ = std::make_unique<Run>();
  current_->request = std::move(request);
  state_ = HeatmapJobState::running;
  Run* run = current_.get();
  current_->thread = std::thread([run] { work(*run); });
}

void HeatmapJob::cancel() {
  if (current_) current_->cancel.request();
}

bool HeatmapJob::poll() {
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
  if (run.heatmap) {
    heatmap_ = std::move(run.heatmap);
    state_ = HeatmapJobState::finished;
  } else if (run.cancelled) {
    state_ = HeatmapJobState::cancelled;
  } else {
    message_ = std::move(run.error);
    state_ = HeatmapJobState::failed;
  }
  current_.reset();
  return true;
}

bool HeatmapJob::wait(double seconds) {
  if (current_) {
    std::unique_lock lock(current_->mutex);
    current_->ended_signal.wait_for(lock, std::chrono::duration<double>(seconds), [this] {
      return current_->ended.load(std::memory_order_acquire);
    });
  }
  poll();
  return state_ != HeatmapJobState::running;
}

double HeatmapJob::progress() const {
  return current_ ? current_->progress.fraction() : 0.0;
}

void HeatmapJob::reweight(const StyleWeights& weights) {
  if (heatmap_) reweight_pair_heatmap(*heatmap_, weights);
}

void HeatmapJob::work(Run& run) {
  const HeatmapRequest& r = run.request;
  try {
    const CanonicalMotion a = canonical_motion(r.motion_a, r.map_a);
    const CanonicalMotion b = canonical_motion(r.motion_b, r.map_b);
    PairHeatmapInput in;
    in.a = &a;
    in.b = &b;
    in.clip_a = r.clip_a;
    in.clip_b = r.clip_b;
    in.same_clip = r.clip_a == r.clip_b;
    in.style = r.style.style;
    in.weights = r.weights;
    in.distance_min = r.distance_min;
    in.distance_max = r.distance_max;
    in.candidates = r.candidates;
    in.max_cells = r.max_cells;
    in.pool = r.pool;
    in.progress = &run.progress;
    in.cancel = &run.cancel;
    // Style vectors of the two clips with the library's frozen statistics (as the analysis made
    // them), unless the library has no style stage.
    StyleVectors va, vb;
    std::string error;
    if (r.style_stats.window_count > 0 && !run.cancel.requested()) {
      for (auto [motion, out] : {std::pair{&a, &va}, std::pair{&b, &vb}}) {
        Result<LmaFeatures> f = compute_lma_features(*motion, r.style.lma);
        Result<StyleVectors> v =
            f ? style_vectors(*f, r.style_stats, r.style.style) : Result<StyleVectors>(f.error());
        if (!v) {
          error = v.error().message;
          break;
        }
        *out = std::move(v).value();
      }
      in.style_a = &va;
      in.style_b = &vb;
    }
    if (!error.empty()) {
      run.error = error;
    } else if (run.cancel.requested()) {
      run.cancelled = true;
    } else {
      Result<PairHeatmap> h = compute_pair_heatmap(in);
      if (!h) {
        run.error = h.error().message;
      } else if (h->cancelled) {
        run.cancelled = true;
      } else {
        run.heatmap = std::make_unique<PairHeatmap>(std::move(h).value());
      }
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
