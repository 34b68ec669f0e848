#include "core/synthesis/policy_walker.h"

#include <limits>
#include <string>

#include "core/synthesis/style_guide.h"

namespace ks::policy_detail {

namespace {

// Mixes the seed with the number of segments so that each extension point has its own stream.
uint64_t stream_seed(uint64_t seed, size_t segments) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<uint64_t>(segments) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A node the dance has not played (far enough back that no memory reaches it).
constexpr int64_t kNeverPlayed = std::numeric_limits<int64_t>::min() / 2;

}  // namespace

void count_source(Source source, PolicyStats& stats) {
  if (source == Source::early) ++stats.early_takes;
  if (source == Source::recent_fallback) ++stats.recent_fallbacks;
  if (source == Source::same_clip_fallback) ++stats.same_clip_fallbacks;
}

Walker::Walker(const MotionGraph& graph, const CandidateTable& table, const PolicyOptions& options,
               Composition& dance)
    : graph_(graph),
      table_(table),
      options_(options),
      dance_(dance),
      random_(stream_seed(options.seed, dance.segments.size())),
      rule_(graph, options.min_segment,
            options.plan ? options.plan->allowed : std::vector<bool>()) {
  for (const CompositionTransition& tr : dance.transitions) ++visits_[tr.candidate_row];
  if (options.novelty_memory > 0) {
    played_at_.assign(static_cast<size_t>(graph.node_count()), kNeverPlayed);
  }
  for (size_t k = 0; k + 1 < dance.segments.size(); ++k) {
    remember(dance.segments[k], dance_start_);
    dance_start_ += dance.segments[k].length();
  }
}

void Walker::remember(const CompositionSegment& seg, int64_t start) {
  if (played_at_.empty()) return;
  for (int32_t f = seg.first; f <= seg.last; ++f) {
    const int32_t v = graph_.node(seg.clip, f);
    if (v >= 0) played_at_[static_cast<size_t>(v)] = start + (f - seg.first);
  }
}

bool Walker::stale(int32_t entry, int32_t from) const {
  if (played_at_.empty()) return false;
  const GraphLibrary& lib = *graph_.library;
  const CompositionSegment& seg = dance_.segments.back();
  const int32_t leave = graph_.node_frame(from);
  const int64_t now = dance_start_ + (leave - seg.first);
  const int32_t clip = lib.dst_clip[entry], land = lib.next_node[entry];
  const int32_t end = std::min(lib.clip_node_begin[clip + 1], land + options_.min_segment);
  for (int32_t u = land; u < end; ++u) {
    const int32_t f = graph_.node_frame(u);
    // The last segment's frames up to the leaving one are being played now.
    const bool playing = clip == seg.clip && f >= seg.first && f <= leave;
    const int64_t at =
        playing ? dance_start_ + (f - seg.first) : played_at_[static_cast<size_t>(u)];
    if (now - at <= options_.novelty_memory) return true;
  }
  return false;
}

Result<int32_t> Walker::start_clip() {
  const std::string m = std::to_string(options_.min_segment);
  int32_t clip = options_.start_clip;
  if (clip < 0) {
    std::vector<int32_t> clips;
    for (int32_t a = 0; a < graph_.clip_count(); ++a) {
      if (first_start(a) >= 0) clips.push_back(a);
    }
    if (clips.empty()) {
      return Error{"policy: no frame of the graph can start a segment of " + m +
                   " frames that leads on (min_segment; fewer frames, or more clips allowed?)"};
    }
    return clips[random_.below(clips.size())];
  }
  if (clip >= graph_.clip_count() || first_kept(clip) < 0) {
    return Error{"policy: start clip " + std::to_string(clip) + " has no kept frame"};
  }
  if (options_.plan && !options_.plan->allows(clip)) {
    return Error{"policy: start clip " + std::to_string(clip) + " is excluded by the plan"};
  }
  if (options_.start_frame < 0 && first_start(clip) < 0) {
    return Error{"policy: no frame of start clip " + std::to_string(clip) +
                 " can start a segment of " + m + " frames that leads on (min_segment)"};
  }
  return clip;
}

// The kept frame most like the example's first window (within the start clip if given).
Status Walker::start_like_example(int32_t& clip, int32_t& frame) {
  const int ex = options_.guide->example_frame(0);
  double best = -std::numeric_limits<double>::infinity();
  const int32_t c0 = options_.start_clip < 0 ? 0 : options_.start_clip;
  const int32_t c1 = options_.start_clip < 0 ? graph_.clip_count() : options_.start_clip + 1;
  const GraphLibrary& lib = *graph_.library;
  for (int32_t v = lib.clip_node_begin[c0]; v < lib.clip_node_begin[c1]; ++v) {
    if (!rule_.can_start(v)) continue;
    Result<double> s = example_similarity(*options_.guide, graph_.params, ex, graph_.node_clip(v),
                                          graph_.node_frame(v));
    if (!s) return s.error();
    if (*s > best) {
      best = *s;
      clip = graph_.node_clip(v);
      frame = graph_.node_frame(v);
    }
  }
  return Ok{};
}

Status Walker::start() {
  Result<int32_t> chosen = start_clip();
  if (!chosen) return chosen.error();
  int32_t clip = *chosen;
  int32_t frame = options_.start_frame;
  const bool follow = options_.kind == PolicyKind::example ||
                      (options_.kind == PolicyKind::global && options_.guide->has_example());
  if (frame < 0 && follow) {
    if (Status s = start_like_example(clip, frame); !s) return s;
  }
  if (frame < 0) {
    std::vector<int32_t> frames;
    const GraphLibrary& lib = *graph_.library;
    for (int32_t v = lib.clip_node_begin[clip]; v < lib.clip_node_begin[clip + 1]; ++v) {
      if (rule_.can_start(v)) frames.push_back(graph_.node_frame(v));
    }
    frame = frames[random_.below(frames.size())];
  } else if (!graph_.kept(clip, frame)) {
    return Error{"policy: start frame " + std::to_string(frame) + " of clip " +
                 std::to_string(clip) + " is not in the graph"};
  } else if (!rule_.can_start(graph_.node(clip, frame))) {
    return cannot_start(clip, frame);
  }
  dance_.segments.push_back({clip, frame, frame});
  dance_start_ = 0;
  return Ok{};
}

Error Walker::cannot_start(int32_t clip, int32_t frame) const {
  return Error{"policy: clip " + std::to_string(clip) + " frame " + std::to_string(frame) +
               " cannot start a segment of " + std::to_string(options_.min_segment) +
               " frames that leads on (min_segment)"};
}

Status Walker::check_continuation() const {
  const CompositionSegment& seg = dance_.segments.back();
  if (!graph_.kept(seg.clip, seg.first)) {
    return Error{"policy: the composition does not end on a frame of the graph"};
  }
  if (!rule_.can_start(graph_.node(seg.clip, seg.first))) return cannot_start(seg.clip, seg.first);
  return Ok{};
}

int Walker::draw_interval() {
  return static_cast<int>(random_.between(options_.min_interval, options_.max_interval));
}

StepFrames Walker::begin_step() {
  const CompositionSegment& seg = dance_.segments.back();
  return step_frames(seg.clip, graph_.node(seg.clip, seg.first), draw_interval());
}

StepFrames Walker::step_frames(int32_t clip, int32_t first, int interval) const {
  StepFrames f;
  f.clip = clip;
  f.first = first;
  f.earliest = rule_.earliest_exit(first);
  f.run_end = run_end(first);
  f.forced = first + interval - 1;
  return f;
}

void Walker::commit_choice(const Choice& choice) {
  CompositionSegment& seg = dance_.segments.back();
  const int32_t row = graph_.library->row[choice.entry];
  CompositionTransition tr = transition_from_candidate(table_, row, graph_.score(choice.entry));
  seg.last = graph_.node_frame(choice.node);
  remember(seg, dance_start_);
  dance_start_ += seg.length();
  dance_.transitions.push_back(tr);
  dance_.segments.push_back({tr.dst_clip, tr.dst_frame + 1, tr.dst_frame + 1});
  ++visits_[row];
  ++stats.transitions;
}

Error Walker::dead_end(int32_t clip, int32_t run_end) const {
  return Error{"policy: dead end at clip " + std::to_string(clip) + " frame " +
               std::to_string(graph_.node_frame(run_end)) + " (the graph is not pruned?)"};
}

void Walker::finish() {
  CompositionSegment& seg = dance_.segments.back();
  const int32_t v0 = graph_.node(seg.clip, seg.first);
  const int32_t e = run_end(v0);
  const int32_t length = std::max(draw_interval(), options_.min_segment);
  seg.last = graph_.node_frame(std::min(e, v0 + length - 1));
}

int32_t Walker::first_kept(int32_t clip) const {
  const GraphLibrary& lib = *graph_.library;
  for (int32_t v = lib.clip_node_begin[clip]; v < lib.clip_node_begin[clip + 1]; ++v) {
    if (graph_.node_kept[v]) return v;
  }
  return -1;
}

int32_t Walker::first_start(int32_t clip) const {
  const GraphLibrary& lib = *graph_.library;
  for (int32_t v = lib.clip_node_begin[clip]; v < lib.clip_node_begin[clip + 1]; ++v) {
    if (rule_.can_start(v)) return v;
  }
  return -1;
}

int32_t Walker::run_end(int32_t v) const {
  const int32_t end = graph_.library->clip_node_begin[graph_.node_clip(v) + 1];
  while (v + 1 < end && graph_.node_kept[v + 1]) ++v;
  return v;
}

bool Walker::recent(int32_t clip) const {
  const size_t n = dance_.segments.size();
  const size_t k = std::min<size_t>(n, static_cast<size_t>(options_.avoid_recent));
  for (size_t i = n - k; i < n; ++i) {
    if (dance_.segments[i].clip == clip) return true;
  }
  return false;
}

int Walker::visits(int64_t row) const {
  const auto it = visits_.find(row);
  return it == visits_.end() ? 0 : it->second;
}

}  // namespace ks::policy_detail
