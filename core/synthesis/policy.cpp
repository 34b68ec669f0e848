// The public entry points of policy.h: names, option checks, and the walk that runs a policy
// (the rules themselves are in policy_greedy.cpp and policy_global.cpp).

#include "core/synthesis/policy.h"

#include <cmath>
#include <string>

#include "core/synthesis/policy_walker.h"

namespace ks {

namespace {

// The composer reads the library's motions (cut velocity) and, when it weighs style, its style
// vectors (checked when its targets are scored).
Status check_compose_guide(const MotionGraph& graph, const PolicyOptions& o) {
  if (!o.guide) return Error{"policy compose: needs a style guide (library style vectors)"};
  const size_t clips = static_cast<size_t>(graph.clip_count());
  if (o.guide->library_motions.size() != clips) {
    return Error{"policy compose: the guide has motions for " +
                 std::to_string(o.guide->library_motions.size()) + " clips, the graph has " +
                 std::to_string(clips)};
  }
  return Ok{};
}

// Checks that the guide has what the policy and the graph's method read.
Status check_guide(const MotionGraph& graph, const PolicyOptions& o) {
  if (o.kind == PolicyKind::compose) return check_compose_guide(graph, o);
  if (o.kind != PolicyKind::example && o.kind != PolicyKind::global) return Ok{};
  const std::string name = policy_name(o.kind);
  const StyleGuide* guide = o.guide;
  if (!guide) return Error{"policy " + name + ": needs a style guide (library style vectors)"};
  const bool mg = graph.params.method == GraphMethod::mg;
  const size_t clips = static_cast<size_t>(graph.clip_count());
  const bool need_vectors = o.kind == PolicyKind::global || !mg;
  if (need_vectors && guide->library.size() != clips) {
    return Error{"policy " + name + ": the guide has style vectors for " +
                 std::to_string(guide->library.size()) + " clips, the graph has " +
                 std::to_string(clips)};
  }
  if (o.kind == PolicyKind::example && !guide->has_example()) {
    return Error{"policy example: the guide has no example clip"};
  }
  if (guide->has_example() && need_vectors && !guide->example) {
    return Error{"policy " + name + ": the guide has no style vectors of the example"};
  }
  if (guide->example && guide->example->rows() == 0) {
    return Error{"policy " + name + ": the example is too short for one window"};
  }
  if (o.kind == PolicyKind::example && mg) {
    if (guide->example_motion.frame_count < kWindowLength) {
      return Error{
          "policy example: the example motion is missing or shorter than one 35-frame "
          "window"};
    }
    if (guide->library_motions.size() != clips) {
      return Error{"policy example: mg needs the library motions in the guide"};
    }
    if (!(guide->distance_max > guide->distance_min)) {
      return Error{"policy example: the guide's posture distance range is empty"};
    }
  }
  return Ok{};
}

// The composer's weights, memory and search.
Status validate_compose_options(const PolicyOptions& o) {
  const ComposeOptions& c = o.compose;
  const ComposeWeights& w = c.weights;
  for (double x : {w.style, w.replay, w.reuse, w.cut, w.match, w.velocity, w.length}) {
    if (!(x >= 0.0) || !std::isfinite(x)) {
      return Error{"policy compose: weights must be finite and >= 0"};
    }
  }
  if (!(c.memory_seconds > 0.0) || !(c.reuse_memory_seconds > 0.0)) {
    return Error{"policy compose: memory times must be > 0 seconds"};
  }
  if (c.reuse_frames < 0) return Error{"policy compose: reuse_frames must be >= 0"};
  if (!(c.long_replay_seconds > 0.0) || !(c.long_replay_window_seconds > 0.0)) {
    return Error{"policy compose: long-replay times must be > 0 seconds"};
  }
  if (c.horizon < 1) return Error{"policy compose: horizon must be >= 1"};
  if (c.max_segment < o.max_interval) {
    return Error{"policy compose: max_segment must be >= max_interval"};
  }
  if (!(c.reach_share > 0.0 && c.reach_share <= 1.0)) {
    return Error{"policy compose: reach_share must be in (0, 1]"};
  }
  return Ok{};
}

}  // namespace

const char* policy_name(PolicyKind kind) {
  switch (kind) {
    case PolicyKind::highest:
      return "highest";
    case PolicyKind::random:
      return "random";
    case PolicyKind::example:
      return "example";
    case PolicyKind::global:
      return "global";
    case PolicyKind::compose:
      return "compose";
  }
  return "?";
}

Result<PolicyKind> parse_policy(const std::string& name) {
  for (PolicyKind k : {PolicyKind::highest, PolicyKind::random, PolicyKind::example,
                       PolicyKind::global, PolicyKind::compose}) {
    if (name == policy_name(k)) return k;
  }
  return Error{"unknown policy '" + name +
               "' (expected compose, highest, random, example or global)"};
}

Status validate_policy_options(const PolicyOptions& o) {
  if (o.kind != PolicyKind::highest && o.kind != PolicyKind::random &&
      o.kind != PolicyKind::example && o.kind != PolicyKind::global &&
      o.kind != PolicyKind::compose) {
    return Error{"policy: unknown selection rule"};
  }
  if (o.kind == PolicyKind::compose) {
    if (Status s = validate_compose_options(o); !s) return s;
  }
  if (o.beam_width < 1) return Error{"policy: beam_width must be >= 1"};
  if ((o.kind == PolicyKind::example || o.kind == PolicyKind::global ||
       o.kind == PolicyKind::compose) &&
      !o.guide) {
    return Error{std::string("policy ") + policy_name(o.kind) +
                 ": needs a style guide (library style vectors" +
                 (o.kind == PolicyKind::example ? " and an example clip)" : ")")};
  }
  if (o.min_interval < 1 || o.max_interval < o.min_interval) {
    return Error{"policy: intervals must satisfy 1 <= min <= max"};
  }
  if (o.min_segment < 1) return Error{"policy: min_segment must be >= 1 frame"};
  if (o.avoid_recent < 0) return Error{"policy: avoid_recent must be >= 0"};
  if (o.lookahead < 1) return Error{"policy: lookahead must be >= 1"};
  if (o.novelty_memory < 0) return Error{"policy: novelty_memory must be >= 0 frames"};
  if (o.start_frame >= 0 && o.start_clip < 0) {
    return Error{"policy: a start frame needs a start clip"};
  }
  return Ok{};
}

Status extend_composition(const MotionGraph& graph, const CandidateTable& table,
                          const PolicyOptions& options, int transitions, Composition& composition,
                          PolicyStats* stats) {
  if (Status s = validate_policy_options(options); !s) return s;
  if (transitions < 0) return Error{"policy: negative number of transitions"};
  if (!graph.library) return Error{"policy: the graph was never built"};
  if (static_cast<int64_t>(table.size()) != graph.stats.candidates) {
    return Error{"policy: the candidate table is not the one the graph was built from"};
  }
  if (Status s = validate_composition(composition, graph.library->frame_counts); !s) return s;
  if (Status s = check_guide(graph, options); !s) return s;
  if (options.plan) {
    if (Status s = validate_compose_plan(*options.plan, graph.library->frame_counts); !s) {
      return Error{"policy: plan: " + s.error().message};
    }
  }
  Composition next = composition;
  policy_detail::Walker walker(graph, table, options, next);
  if (next.segments.empty()) {
    if (Status s = walker.start(); !s) return s;
  } else if (Status s = walker.check_continuation(); !s) {
    return s;
  }
  if (options.kind == PolicyKind::global) {
    if (Status s = policy_detail::run_global(walker, transitions); !s) return s;
  } else if (options.kind == PolicyKind::compose) {
    if (Status s = policy_detail::run_compose(walker, transitions); !s) return s;
  } else {
    for (int n = 0; n < transitions; ++n) {
      Status s = options.kind == PolicyKind::example ? policy_detail::step_example(walker)
                                                     : policy_detail::step_greedy(walker);
      if (!s) return s;
    }
  }
  if (options.kind != PolicyKind::compose) walker.finish();  // compose ends its own dance
  if (stats) *stats = walker.stats;
  composition = std::move(next);
  return Ok{};
}

Result<Composition> compose(const MotionGraph& graph, const CandidateTable& table,
                            const PolicyOptions& options, int transitions, PolicyStats* stats) {
  Composition c;
  if (Status s = extend_composition(graph, table, options, transitions, c, stats); !s) {
    return s.error();
  }
  return c;
}

}  // namespace ks
