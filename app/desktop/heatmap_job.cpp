#include "app/desktop/heatmap_job.h"

#include <utility>

#include "app/desktop/analysed_clips.h"
#include "core/analysis/lma_features.h"
#include "core/motion/canonical_motion.h"

namespace ks::desktop {

Result<HeatmapRequest> make_heatmap_request(const CachedAnalysis& analysis,
                                            const CandidateTable& table,
                                            std::span<const LoadedClip> clips,
                                            std::span<const std::string> paths, int32_t clip_a,
                                            int32_t clip_b, const StyleWeights& weights) {
  const int32_t n = static_cast<int32_t>(analysis.clips.size());
  if (clip_a < 0 || clip_a >= n || clip_b < 0 || clip_b >= n) {
    return Error{"pick two clips of the analysed library"};
  }
  const AnalysedClipFinder finder(clips, paths);
  Result<LoadedClip> a = finder.find(analysis.clips[static_cast<size_t>(clip_a)]);
  if (!a) return a.error();
  Result<LoadedClip> b = finder.find(analysis.clips[static_cast<size_t>(clip_b)]);
  if (!b) return b.error();
  Result<std::vector<HeatmapCandidate>> candidates = pair_candidates(table, clip_a, clip_b);
  if (!candidates) return candidates.error();
  HeatmapRequest r;
  r.clip_a = clip_a;
  r.clip_b = clip_b;
  r.motion_a = std::move(a->clip);
  r.map_a = a->map;
  r.motion_b = std::move(b->clip);
  r.map_b = b->map;
  r.style_stats = analysis.style_stats;
  r.weights = weights;
  r.distance_min = analysis.distance_min;
  r.distance_max = analysis.distance_max;
  r.candidates = std::move(candidates).value();
  return r;
}

namespace {

// One run on the job's thread: canonical joints, style vectors, then the map.
RunOutcome<PairHeatmap> compute(const HeatmapRequest& r, StageProgress& progress,
                                const CancelFlag& cancel) {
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
  in.progress = &progress;
  in.cancel = &cancel;
  // Style vectors of the two clips with the library's frozen statistics (as the analysis made
  // them), unless the library has no style stage.
  StyleVectors va, vb;
  std::string error;
  if (r.style_stats.window_count > 0 && !cancel.requested()) {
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
  if (!error.empty()) return Error{error};
  if (cancel.requested()) return std::nullopt;
  Result<PairHeatmap> h = compute_pair_heatmap(in);
  if (h && h->cancelled) return std::nullopt;
  return h;
}

}  // namespace

void HeatmapJob::start(HeatmapRequest request) {
  BackgroundRun::start(
      [request = std::move(request)](StageProgress& progress, const CancelFlag& cancel) {
        return compute(request, progress, cancel);
      });
}

void HeatmapJob::reweight(const StyleWeights& weights) {
  if (PairHeatmap* map = result()) reweight_pair_heatmap(*map, weights);
}

}  // namespace ks::desktop
