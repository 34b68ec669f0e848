#include "app/desktop/recompose.h"

#include <algorithm>
#include <chrono>

#include "core/io/analysis_cache.h"
#include "core/workflow/dance_duration.h"

namespace ks::desktop {

Status compose_rest(const MotionGraph& graph, const CandidateTable& table,
                    const PolicyOptions& options, int64_t frame, std::span<const int64_t> starts,
                    int transitions, Composition& d, CutTermsList& terms) {
  const CompositionLocation at = locate_frame(d, starts, frame);
  if (at.segment < 0) return Error{"the playhead is outside the dance"};
  // The policy continues from a segment's first frame, which must still be in the graph (the
  // sliders may have moved since the dance was made).
  int32_t keep = at.segment;
  while (keep > 0 && !graph.kept(d.segments[static_cast<size_t>(keep)].clip,
                                 d.segments[static_cast<size_t>(keep)].first)) {
    --keep;
  }
  const CompositionSegment from = d.segments[static_cast<size_t>(keep)];
  if (!graph.kept(from.clip, from.first)) {
    return Error{"the graph as set now no longer reaches this part of the dance: generate anew"};
  }
  const int32_t played = keep == at.segment ? at.frame - from.first + 1 : 0;
  const int more = std::max(transitions - keep, 1);
  terms.resize(static_cast<size_t>(keep));
  d.segments.resize(static_cast<size_t>(keep) + 1);
  d.transitions.resize(static_cast<size_t>(keep));
  // The first new cut comes after the playhead: its interval reaches at least that far.
  PolicyOptions first = options;
  if (played > first.min_interval) {
    first.max_interval = played + (options.max_interval - options.min_interval);
    first.min_interval = played;
  }
  PolicyStats stats;
  if (Status step = extend_composition(graph, table, first, 1, d, &stats); !step) return step;
  terms.insert(terms.end(), stats.cut_terms.begin(), stats.cut_terms.end());
  if (more == 1) return Ok{};
  PolicyStats rest_stats;
  Status rest = extend_composition(graph, table, options, more - 1, d, &rest_stats);
  terms.insert(terms.end(), rest_stats.cut_terms.begin(), rest_stats.cut_terms.end());
  return rest;
}

Result<RecomposedDance> recompose(const RecomposeRequest& r, const CancelFlag& cancel) {
  if (!r.graph || r.table == nullptr) return Error{"no graph"};
  const auto start = std::chrono::steady_clock::now();
  PolicyOptions options = r.options;
  options.plan = r.plan ? &*r.plan : nullptr;
  RecomposedDance out;
  out.dance_version = r.dance_version;
  out.blend = r.blend;
  out.anew = r.frame < 0 || r.dance.empty();
  if (out.anew) {
    DanceDurationOptions duration;
    duration.policy = options;
    duration.transitions = r.transitions;
    duration.seconds = r.seconds;
    Result<ComposedDance> made = compose_for_duration(*r.graph, *r.table, duration);
    if (!made) return made.error();
    out.dance = std::move(made->composition);
    out.terms.assign(made->stats.cut_terms.begin(), made->stats.cut_terms.end());
  } else {
    out.dance = r.dance;
    out.terms = r.terms;
    if (Status s = compose_rest(*r.graph, *r.table, options, r.frame, r.starts, r.transitions,
                                out.dance, out.terms);
        !s) {
      return s.error();
    }
  }
  if (cancel.requested()) return Error{"cancelled"};  // a newer request supersedes this one
  Result<Clip> baked = bake_composition(out.dance, r.clips, r.blend, "dance");
  if (baked) {
    out.baked = std::move(baked).value();
  } else {
    out.bake_error = baked.error().message;
  }
  out.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace ks::desktop
