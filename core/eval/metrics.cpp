#include "core/eval/metrics.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <tuple>

#include "core/synthesis/seeded_random.h"
#include "core/synthesis/segment_rule.h"
#include "core/synthesis/transition_blend.h"

namespace ks {

namespace {

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

Status validate_label_costs(const LabelCosts& costs, size_t clip_count) {
  if (costs.label_count < 0) return Error{"eval: negative label count"};
  if (costs.clip_label.size() != clip_count) {
    return Error{"eval: " + std::to_string(costs.clip_label.size()) + " clip labels for " +
                 std::to_string(clip_count) + " clips"};
  }
  const size_t n = static_cast<size_t>(costs.label_count);
  if (costs.distance.size() != n * n) return Error{"eval: the label distance table is not n × n"};
  for (double d : costs.distance) {
    if (!std::isfinite(d)) return Error{"eval: a label distance is not finite"};
  }
  for (int32_t l : costs.clip_label) {
    if (l < -1 || l >= costs.label_count) return Error{"eval: clip label out of range"};
  }
  return Ok{};
}

double same_label_chance(const LabelCosts& costs) {
  std::vector<int64_t> count(costs.label_count, 0);
  int64_t n = 0;
  for (int32_t l : costs.clip_label) {
    if (l < 0) continue;
    ++count[l];
    ++n;
  }
  if (n < 2) return 0.0;
  double pairs = 0.0;
  for (int64_t c : count) pairs += static_cast<double>(c) * static_cast<double>(c - 1);
  return pairs / (static_cast<double>(n) * static_cast<double>(n - 1));
}

TransitionScore score_transitions(const Composition& composition, const LabelCosts& costs) {
  TransitionScore s;
  s.transitions = static_cast<int64_t>(composition.transitions.size());
  std::set<std::tuple<int32_t, int32_t, int32_t, int32_t>> distinct;
  for (const CompositionTransition& t : composition.transitions) {
    distinct.emplace(t.src_clip, t.src_frame, t.dst_clip, t.dst_frame);
    const int32_t a = costs.clip_label[t.src_clip], b = costs.clip_label[t.dst_clip];
    if (a < 0 || b < 0) continue;
    ++s.labelled;
    const double d = t.src_clip == t.dst_clip ? 0.0 : costs.cost(a, b);
    s.cost_sum += d;
    if (a == b) ++s.same_label;
    if (t.src_clip == t.dst_clip) ++s.within_clip;
  }
  std::set<int32_t> clips;
  for (const CompositionSegment& seg : composition.segments) clips.insert(seg.clip);
  s.distinct_clips = static_cast<int64_t>(clips.size());
  s.distinct_transitions = static_cast<int64_t>(distinct.size());
  return s;
}

RunSummary summarize_runs(std::span<const TransitionScore> runs,
                          std::span<const RepetitionScore> repetition) {
  RunSummary out;
  out.runs = static_cast<int>(runs.size());
  std::vector<double> cost, share, within, cross, distinct, clips;
  for (const TransitionScore& r : runs) {
    out.transitions += r.transitions;
    cost.push_back(r.cost());
    share.push_back(r.same_label_share());
    within.push_back(r.within_clip_share());
    cross.push_back(r.cross_clip_same_label_share());
    distinct.push_back(r.transitions > 0 ? static_cast<double>(r.distinct_transitions) /
                                               static_cast<double>(r.transitions)
                                         : 0.0);
    clips.push_back(static_cast<double>(r.distinct_clips));
  }
  out.cost = mean_of(cost);
  out.cost_sd = sample_sd(cost);
  out.same_label_share = mean_of(share);
  out.same_label_share_sd = sample_sd(share);
  out.within_clip_share = mean_of(within);
  out.cross_clip_same_label_share = mean_of(cross);
  out.distinct_transition_share = mean_of(distinct);
  out.distinct_clips = mean_of(clips);
  std::vector<double> repeat, longest, short_share;
  for (const RepetitionScore& r : repetition) {
    repeat.push_back(r.repeat_share());
    longest.push_back(r.longest_repeat_s());
    short_share.push_back(r.short_segment_share());
  }
  out.repeat_share = mean_of(repeat);
  out.longest_repeat_s = mean_of(longest);
  out.short_segment_share = mean_of(short_share);
  return out;
}

EdgeLabelScore score_graph_edges(const MotionGraph& graph, const LabelCosts& costs) {
  EdgeLabelScore s;
  s.per_label.resize(costs.label_count);
  int32_t labelled_clips = 0;
  for (int32_t l : costs.clip_label) {
    if (l < 0) continue;
    ++labelled_clips;
    ++s.per_label[l].clips;
  }
  for (LabelEdgeShare& p : s.per_label) {
    p.chance = labelled_clips > 1 ? static_cast<double>(p.clips - 1) / (labelled_clips - 1) : 0.0;
  }
  const GraphLibrary& lib = *graph.library;
  double chance_sum = 0.0;
  for (int32_t v = 0; v < graph.node_count(); ++v) {
    const int32_t src = lib.node_clip[v];
    graph.for_each_transition(v, [&](int32_t k) {
      ++s.edges;
      const int32_t dst = lib.dst_clip[k];
      if (dst == src) return;
      ++s.cross_clip_edges;
      const int32_t a = costs.clip_label[src], b = costs.clip_label[dst];
      if (a < 0 || b < 0) return;
      ++s.labelled;
      s.cost_sum += costs.cost(a, b);
      chance_sum += s.per_label[a].chance;
      ++s.per_label[a].edges;
      if (a == b) {
        ++s.same_label;
        ++s.per_label[a].same_label;
      }
    });
  }
  s.chance = s.labelled > 0 ? chance_sum / static_cast<double>(s.labelled) : 0.0;
  return s;
}

double edge_reduction(int64_t mg_edges, int64_t lma_edges) {
  if (mg_edges <= 0) return 0.0;
  return 1.0 - static_cast<double>(lma_edges) / static_cast<double>(mg_edges);
}

int64_t transitions_along(const MotionGraph& graph, const Composition& composition, int64_t first,
                          int64_t count) {
  int64_t n = 0;
  int64_t d = 0;
  const int64_t end = first + count;
  for (const CompositionSegment& seg : composition.segments) {
    for (int32_t f = seg.first; f <= seg.last; ++f, ++d) {
      if (d < first || d >= end) continue;
      const int32_t v = graph.node(seg.clip, f);
      if (v < 0) continue;
      for (int32_t k = graph.library->row_begin[v]; k < graph.library->row_begin[v + 1]; ++k) {
        n += graph.entry_pass[k] != 0 ? 1 : 0;
      }
    }
    if (d >= end) break;
  }
  return n;
}

Result<StartFrame> common_start(std::span<const MotionGraph* const> graphs, uint64_t seed,
                                const PolicyOptions* policy) {
  if (graphs.empty()) return Error{"eval: no graph to start in"};
  const MotionGraph& g0 = *graphs[0];
  for (const MotionGraph* g : graphs) {
    if (g->node_count() != g0.node_count() || g->clip_count() != g0.clip_count()) {
      return Error{"eval: the graphs come from different libraries"};
    }
  }
  std::vector<SegmentRule> rules;
  if (policy) {
    const std::vector<bool> none;
    const std::vector<bool>& allowed = policy->plan ? policy->plan->allowed : none;
    for (const MotionGraph* g : graphs) rules.emplace_back(*g, policy->min_segment, allowed);
  }
  auto start_in_all = [&](int32_t v) {
    for (const MotionGraph* g : graphs) {
      if (!g->node_kept[v]) return false;
    }
    for (const SegmentRule& r : rules) {
      if (!r.can_start(v)) return false;
    }
    return true;
  };
  std::vector<int32_t> clips;
  const GraphLibrary& lib = *g0.library;
  for (int32_t c = 0; c < g0.clip_count(); ++c) {
    for (int32_t v = lib.clip_node_begin[c]; v < lib.clip_node_begin[c + 1]; ++v) {
      if (start_in_all(v)) {
        clips.push_back(c);
        break;
      }
    }
  }
  if (clips.empty()) {
    return Error{policy ? "eval: no frame can start a segment of " +
                              std::to_string(policy->min_segment) +
                              " frames in every graph (no common start; lower min_segment)"
                        : std::string("eval: no frame is kept in every graph (no common start)")};
  }
  SeededRandom rng(seed);
  const int32_t given = policy ? policy->start_clip : -1;
  if (given >= 0 && std::find(clips.begin(), clips.end(), given) == clips.end()) {
    return Error{"no frame of start clip " + std::to_string(given) + " can start a segment of " +
                 std::to_string(policy->min_segment) + " frames in every graph"};
  }
  const int32_t clip = given >= 0 ? given : clips[rng.below(clips.size())];
  if (given >= 0 && policy->start_frame >= 0) {
    const int32_t v = g0.node(clip, policy->start_frame);
    if (v < 0 || !start_in_all(v)) {
      return Error{"frame " + std::to_string(policy->start_frame) + " of start clip " +
                   std::to_string(clip) + " cannot start a segment of " +
                   std::to_string(policy->min_segment) + " frames in every graph"};
    }
    return StartFrame{clip, policy->start_frame};
  }
  std::vector<int32_t> frames;
  for (int32_t v = lib.clip_node_begin[clip]; v < lib.clip_node_begin[clip + 1]; ++v) {
    if (start_in_all(v)) frames.push_back(g0.node_frame(v));
  }
  return StartFrame{clip, frames[rng.below(frames.size())]};
}

int32_t LabelSchedule::at(int64_t frame) const {
  if (start_frame.empty()) return -1;
  const auto it = std::upper_bound(start_frame.begin(), start_frame.end(), frame);
  if (it == start_frame.begin()) return label.front();
  return label[(it - start_frame.begin()) - 1];
}

Status validate_label_schedule(const LabelSchedule& s, int32_t label_count) {
  if (s.start_frame.empty()) return Error{"eval: the example label schedule is empty"};
  if (s.start_frame.size() != s.label.size()) return Error{"eval: schedule sizes differ"};
  if (s.start_frame[0] != 0) return Error{"eval: the example label schedule must start at 0"};
  for (size_t i = 0; i < s.label.size(); ++i) {
    if (s.label[i] < 0 || s.label[i] >= label_count) {
      return Error{"eval: example label out of range"};
    }
    if (i > 0 && s.start_frame[i] <= s.start_frame[i - 1]) {
      return Error{"eval: the example label schedule's frames must ascend"};
    }
  }
  return Ok{};
}

Result<LabelSchedule> parse_label_schedule(const std::string& text,
                                           const std::vector<std::string>& label_names) {
  auto lower = [](std::string x) {
    for (char& ch : x) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return x;
  };
  LabelSchedule s;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t comma = text.find(',', pos);
    if (comma == std::string::npos) comma = text.size();
    const std::string entry = text.substr(pos, comma - pos);
    pos = comma + 1;
    const size_t at = entry.rfind('@');
    const std::string name = lower(entry.substr(0, at));
    int64_t frame = 0;
    if (at != std::string::npos) {
      const std::string num = entry.substr(at + 1);
      const auto r = std::from_chars(num.data(), num.data() + num.size(), frame);
      if (num.empty() || r.ec != std::errc() || r.ptr != num.data() + num.size() || frame < 0) {
        return Error{"example labels: bad frame in '" + entry + "' (expected label@frame)"};
      }
    }
    int32_t label = -1;
    for (size_t l = 0; l < label_names.size(); ++l) {
      if (lower(label_names[l]) == name) label = static_cast<int32_t>(l);
    }
    if (label < 0) {
      return Error{"example labels: '" + entry.substr(0, at) + "' is not a label of the library"};
    }
    s.start_frame.push_back(frame);
    s.label.push_back(label);
  }
  if (Status v = validate_label_schedule(s, static_cast<int32_t>(label_names.size())); !v) {
    return Error{"example labels '" + text + "': " + v.error().message.substr(6)};
  }
  return s;
}

double example_divergence(const Composition& composition, const LabelCosts& costs,
                          const LabelSchedule& schedule, const StyleGuide& guide, int64_t* scored) {
  const std::vector<int64_t> starts = segment_start_frames(composition);
  double sum = 0.0;
  int64_t n = 0;
  for (size_t k = 0; k < composition.transitions.size(); ++k) {
    const int32_t expected = schedule.at(guide.example_frame(starts[k + 1] - 1));
    const int32_t got = costs.clip_label[composition.transitions[k].dst_clip];
    if (expected < 0 || got < 0) continue;
    sum += costs.cost(expected, got);
    ++n;
  }
  if (scored) *scored = n;
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

std::vector<Vec3> dance_positions(const Composition& c,
                                  std::span<const std::vector<Vec3>> clip_positions, int joints,
                                  int blend_window) {
  const std::vector<FloorTransform> placement = segment_placements(c);
  std::vector<Vec3> out(static_cast<size_t>(c.frame_count()) * joints);
  int64_t d = 0;
  for (size_t k = 0; k < c.segments.size(); ++k) {
    const CompositionSegment& s = c.segments[k];
    const std::vector<Vec3>& p = clip_positions[s.clip];
    for (int32_t f = s.first; f <= s.last; ++f) {
      for (int j = 0; j < joints; ++j) {
        out[(d + f - s.first) * joints + j] = place(placement[k], p[f * joints + j]);
      }
    }
    if (k > 0 && blend_window > 1) {
      const CompositionTransition& t = c.transitions[k - 1];
      const std::vector<Vec3>& a = clip_positions[t.src_clip];
      const int32_t a_frames = static_cast<int32_t>(a.size() / joints);
      const int window = std::min({blend_window, s.length(), a_frames - 1 - t.src_frame});
      for (int q = 0; q < window; ++q) {
        const double alpha = blend_weight(q, window);
        if (alpha <= 0.0) continue;
        const int32_t fa = t.src_frame + 1 + q;
        for (int j = 0; j < joints; ++j) {
          Vec3& o = out[(d + q) * joints + j];
          o = alpha * place(placement[k - 1], a[fa * joints + j]) + (1.0 - alpha) * o;
        }
      }
    }
    d += s.length();
  }
  return out;
}

std::vector<double> transition_jumps(const Composition& c, std::span<const double> changes,
                                     int blend_window) {
  const std::vector<int64_t> starts = segment_start_frames(c);
  std::vector<double> out;
  const int64_t n = static_cast<int64_t>(changes.size());
  for (size_t k = 0; k + 1 < c.segments.size(); ++k) {
    const int64_t cut = starts[k + 1];
    double m = 0.0;
    for (int64_t t = std::max<int64_t>(cut - 1, 0); t <= cut + blend_window && t < n; ++t) {
      m = std::max(m, changes[t]);
    }
    out.push_back(m);
  }
  return out;
}

std::vector<double> window_maxima(std::span<const double> values, int width) {
  std::vector<double> out;
  if (width < 1 || values.size() < static_cast<size_t>(width)) return out;
  // Monotone deque of indices: O(n) for any width.
  std::vector<size_t> dq;
  size_t head = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    while (dq.size() > head && values[dq.back()] <= values[i]) dq.pop_back();
    dq.push_back(i);
    if (dq[head] + width <= i) ++head;
    if (i + 1 >= static_cast<size_t>(width)) out.push_back(values[dq[head]]);
  }
  return out;
}

SmoothnessScore score_smoothness(std::span<const double> jumps,
                                 std::span<const double> clip_changes,
                                 std::span<const double> clip_window_maxima) {
  SmoothnessScore s;
  s.transitions = static_cast<int64_t>(jumps.size());
  std::vector<double> j(jumps.begin(), jumps.end());
  s.median = quantile(j, 0.5);
  s.p95 = quantile(j, 0.95);
  s.max = j.empty() ? 0.0 : *std::max_element(j.begin(), j.end());
  s.clip_p95 = quantile(std::vector<double>(clip_changes.begin(), clip_changes.end()), 0.95);
  int64_t above = 0;
  for (double x : j) above += x > s.clip_p95 ? 1 : 0;
  s.share_above_clip_p95 = j.empty() ? 0.0 : static_cast<double>(above) / j.size();
  if (!clip_window_maxima.empty()) {
    s.clip_window_p95 =
        quantile(std::vector<double>(clip_window_maxima.begin(), clip_window_maxima.end()), 0.95);
    int64_t above_window = 0;
    for (double x : j) above_window += x > s.clip_window_p95 ? 1 : 0;
    s.share_above_clip_window_p95 = j.empty() ? 0.0 : static_cast<double>(above_window) / j.size();
  }
  return s;
}

Result<double> style_drift(const Composition& composition, const StyleGuide& guide,
                           const StyleWeights& weights) {
  if (composition.transitions.empty()) return 0.0;
  const CompositionSegment& start = composition.segments.front();
  const auto clips = static_cast<int32_t>(guide.library.size());
  double sum = 0.0;
  for (const CompositionTransition& t : composition.transitions) {
    if (start.clip < 0 || start.clip >= clips || t.dst_clip < 0 || t.dst_clip >= clips)
      return Error{"style drift: a clip of the dance is not in the style guide"};
    Result<double> s = guide_style_similarity(guide, weights, guide.library[start.clip],
                                              start.first, guide.library[t.dst_clip], t.dst_frame);
    if (!s) return s.error();
    sum += 1.0 - *s;
  }
  return sum / static_cast<double>(composition.transitions.size());
}

}  // namespace ks
