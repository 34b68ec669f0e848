#include "core/workflow/dance_duration.h"

#include <algorithm>
#include <cmath>

namespace ks {
namespace {

constexpr double kFps = 30.0;

// A dance of at least `budget` frames, cut to it. Every segment but the last plays at least one
// frame, usually min_interval or more, so the first guess is close; it doubles until long enough.
Result<ComposedDance> compose_frames(const MotionGraph& graph, const CandidateTable& table,
                                     const PolicyOptions& policy, int64_t budget) {
  const int64_t interval = std::max(policy.min_interval, 1);
  int n = static_cast<int>(std::min<int64_t>(budget / interval + 2, kMaxDanceTransitions));
  ComposedDance out;
  for (;;) {
    out.stats = {};
    Result<Composition> dance = compose(graph, table, policy, n, &out.stats);
    if (!dance) return dance.error();
    out.composition = std::move(*dance);
    if (out.composition.frame_count() >= budget || n >= budget || n >= kMaxDanceTransitions) break;
    n = static_cast<int>(std::min<int64_t>({int64_t{2} * n, budget, kMaxDanceTransitions}));
  }
  truncate_composition(out.composition, budget);
  end_without_sliver(out.composition, policy.min_segment, graph.library->frame_counts);
  // The per-transition counters follow the dance that is kept.
  const size_t kept = out.composition.transitions.size();
  if (out.stats.example_frames.size() > kept) out.stats.example_frames.resize(kept);
  if (out.stats.guide_scores.size() > kept) out.stats.guide_scores.resize(kept);
  return out;
}

}  // namespace

int64_t dance_frames(double seconds) {
  return std::max<int64_t>(1, std::llround(seconds * kFps));
}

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

Result<ComposedDance> compose_for_duration(const MotionGraph& graph, const CandidateTable& table,
                                           const DanceDurationOptions& options) {
  if (options.seconds) {
    const double seconds = *options.seconds;
    if (!(seconds > 0) || seconds > kMaxDanceSeconds) {
      return Error{"dance duration: seconds must be positive (at most a day)"};
    }
    return compose_frames(graph, table, options.policy, dance_frames(seconds));
  }
  if (options.transitions < 0 || options.transitions > kMaxDanceTransitions) {
    return Error{"dance duration: transitions must be from 0 to " +
                 std::to_string(kMaxDanceTransitions)};
  }
  ComposedDance out;
  Result<Composition> dance =
      compose(graph, table, options.policy, options.transitions, &out.stats);
  if (!dance) return dance.error();
  out.composition = std::move(*dance);
  return out;
}

}  // namespace ks
