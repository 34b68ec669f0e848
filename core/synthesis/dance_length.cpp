#include "core/synthesis/dance_length.h"

#include <algorithm>

namespace ks {
namespace {

// Drops the per-transition counters of transitions beyond the first `kept`.
void trim_stats(PolicyStats& stats, size_t kept) {
  if (stats.example_frames.size() > kept) stats.example_frames.resize(kept);
  if (stats.guide_scores.size() > kept) stats.guide_scores.resize(kept);
  if (stats.cut_music_times.size() > kept) stats.cut_music_times.resize(kept);
}

}  // namespace

void end_without_sliver(Composition& c, int min_segment, std::span<const int32_t> frame_counts) {
  if (c.segments.size() < 2 || c.segments.back().length() >= min_segment) return;
  const int32_t missing = c.segments.back().length();
  c.segments.pop_back();
  c.transitions.pop_back();
  CompositionSegment& s = c.segments.back();
  s.last = std::min(s.last + missing, frame_counts[static_cast<size_t>(s.clip)] - 1);
}

void truncate_composition(Composition& c, int64_t frames) {
  int64_t played = 0;
  for (size_t k = 0; k < c.segments.size(); ++k) {
    CompositionSegment& s = c.segments[k];
    if (played + s.length() >= frames) {
      s.last = static_cast<int32_t>(s.first + (frames - played) - 1);
      c.segments.resize(k + 1);
      c.transitions.resize(k);
      return;
    }
    played += s.length();
  }
}

// Every segment but the last plays at least one frame, usually min_interval or more, so the
// first guess is close; it doubles until long enough.
Result<Composition> compose_frames(const MotionGraph& graph, const CandidateTable& table,
                                   const PolicyOptions& policy, int64_t frames,
                                   PolicyStats* stats) {
  const int64_t interval = std::max(policy.min_interval, 1);
  int n = static_cast<int>(std::min<int64_t>(frames / interval + 2, kMaxDanceTransitions));
  PolicyStats counted;
  Composition dance;
  for (;;) {
    counted = {};
    Result<Composition> walked = compose(graph, table, policy, n, &counted);
    if (!walked) return walked.error();
    dance = std::move(*walked);
    if (dance.frame_count() >= frames || n >= frames || n >= kMaxDanceTransitions) break;
    n = static_cast<int>(std::min<int64_t>({int64_t{2} * n, frames, kMaxDanceTransitions}));
  }
  truncate_composition(dance, frames);
  end_without_sliver(dance, policy.min_segment, graph.library->frame_counts);
  trim_stats(counted, dance.transitions.size());
  if (stats != nullptr) *stats = std::move(counted);
  return dance;
}

}  // namespace ks
