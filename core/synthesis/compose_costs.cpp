#include "core/synthesis/compose_costs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "core/analysis/style_residual.h"
#include "core/base/quantile.h"
#include "core/motion/velocity_change.h"
#include "core/synthesis/style_guide.h"
#include "core/synthesis/transition_blend.h"

namespace ks::policy_detail {
namespace {

// Velocity changes below this are noise (m/s); a still clip's percentile is floored here.
constexpr double kSmallestChange = 0.05;

uint64_t clip_pair_key(int32_t a, int32_t b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

// The schedule of the run: the plan's targets, or the start clip's own style for the whole dance.
std::vector<StyleTarget> schedule_of(const PolicyOptions& o) {
  if (o.plan && !o.plan->schedule.empty()) return o.plan->schedule;
  StyleTarget own;
  own.name = "own style";
  own.own = true;
  own.frames = std::numeric_limits<int32_t>::max();
  return {own};
}

// The style vectors the targets are ranked in: the guide's own, or movement-normalised ones.
struct TargetSpace {
  const StyleGuide* guide = nullptr;
  std::optional<StyleNeighbourhood> hood;  // residual only
  std::vector<StyleVectors> residual;      // residual only, per clip

  const StyleVectors& library(int32_t clip) const {
    return hood ? residual[static_cast<size_t>(clip)] : guide->library[static_cast<size_t>(clip)];
  }
  // A target's style in this space: a library clip's (or the start's) own offset, an example's
  // that of its nearest library clips.
  Result<StyleVectors> target(const StyleVectors& style, int32_t clip,
                              const StyleWeights& weights) const {
    if (!hood) return style;
    if (clip >= 0) return subtract_style(style, hood->offsets[static_cast<size_t>(clip)]);
    Result<std::vector<int32_t>> near = nearest_clips(*hood, style, weights, guide->style, -1);
    if (!near) return near.error();
    return subtract_style(style, neighbour_offset(*hood, *near));
  }
};

Result<TargetSpace> target_space(const StyleGuide& guide, const StyleWeights& weights,
                                 StyleTargetSpace kind) {
  TargetSpace space;
  space.guide = &guide;
  if (kind == StyleTargetSpace::mean) return space;
  Result<StyleNeighbourhood> hood =
      style_neighbourhood(guide.library, weights, guide.style, -1, guide.takes);
  if (!hood) return hood.error();
  space.residual = residual_library(guide.library, *hood);
  space.hood = std::move(*hood);
  return space;
}

}  // namespace

double replay_weight(int64_t age, double memory) {
  const double a = static_cast<double>(age);
  if (a <= memory) return 1.0;
  return std::max(0.0, 2.0 - a / memory);
}

Result<ComposeCosts> ComposeCosts::make(const MotionGraph& graph, const CandidateTable& table,
                                        const PolicyOptions& o, int32_t start_clip) {
  ComposeCosts c(graph, table, o);
  // check_guide (policy.cpp) made sure the guide has one motion per clip.
  for (const CanonicalMotion& m : o.guide->library_motions) {
    const double p95 = quantile(velocity_changes(m.positions, kRoleCount, m.fps), 0.95);
    c.clip_p95_.push_back(std::max(p95, kSmallestChange));
  }
  c.velocity_.assign(graph.library->row.size(), std::numeric_limits<float>::quiet_NaN());
  const int32_t nodes = graph.node_count();
  c.run_end_.resize(static_cast<size_t>(nodes));
  for (int32_t v = nodes - 1; v >= 0; --v) {
    const bool continues = v + 1 < nodes && graph.node_clip(v + 1) == graph.node_clip(v) &&
                           graph.node_kept[v + 1] && graph.node_kept[v];
    c.run_end_[static_cast<size_t>(v)] = continues ? c.run_end_[static_cast<size_t>(v) + 1] : v;
  }
  const bool style = graph.params.method != GraphMethod::mg || o.compose.style_aware;
  c.weighs_match_ = style && o.compose.weights.match > 0.0;
  // S as the graph weighs it (SPACE dropped for lmamg27), looked up once for every cut.
  c.match_weights_ = guide_weights(graph.params).w;
  c.match_weight_sum_ =
      c.match_weights_[0] + c.match_weights_[1] + c.match_weights_[2] + c.match_weights_[3];
  // mg's T_LMA is not a threshold of its graph: the style-aware term uses the default one.
  c.match_threshold_ =
      std::min(graph.params.method == GraphMethod::mg ? GraphParams{}.t_lma : graph.params.t_lma,
               1.0 - 1e-6);
  if (style && o.compose.weights.style > 0.0) {
    if (Status s = c.score_targets(start_clip); !s) return s.error();
  }
  return c;
}

// Ranks every graph node by S to each target: rank 0 for the most similar window, 1 for the least.
Status ComposeCosts::score_targets(int32_t start_clip) {
  const StyleGuide& guide = *options_->guide;
  if (guide.library.size() != static_cast<size_t>(graph_->clip_count())) {
    return Error{"policy compose: the guide has no style vectors of the library"};
  }
  const StyleWeights weights = guide_weights(graph_->params);
  const int32_t nodes = graph_->node_count();
  Result<TargetSpace> space = target_space(guide, weights, options_->compose.style_target);
  if (!space) return Error{"policy compose: " + space.error().message};
  int64_t begin = 0;
  for (const StyleTarget& t : schedule_of(*options_)) {
    StyleVectors own;
    if (t.own) {
      Result<StyleVectors> mean = mean_style(guide.library[static_cast<size_t>(start_clip)]);
      if (!mean) return Error{"policy compose: own style: " + mean.error().message};
      own = std::move(*mean);
    }
    Result<StyleVectors> target =
        space->target(t.own ? own : t.style, t.own ? start_clip : t.clip, weights);
    if (!target) return Error{"policy compose: target " + t.name + ": " + target.error().message};
    std::vector<double> s(static_cast<size_t>(nodes));
    for (int32_t v = 0; v < nodes; ++v) {
      const int32_t clip = graph_->node_clip(v);
      Result<double> sv = guide_style_similarity(guide, weights, *target, 0, space->library(clip),
                                                 graph_->node_frame(v));
      if (!sv) return Error{"policy compose: target " + t.name + ": " + sv.error().message};
      s[static_cast<size_t>(v)] = *sv;
    }
    std::vector<int32_t> order(static_cast<size_t>(nodes));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int32_t a, int32_t b) { return s[a] > s[b]; });
    ScheduledTarget st;
    st.reach = {t.name, begin, t.frames, -1};
    st.rank.resize(static_cast<size_t>(nodes));
    // Equal similarities share the rank of the first of them, so ties cost the same.
    const double last = std::max<int32_t>(nodes - 1, 1);
    for (int32_t r = 0, tie = 0; r < nodes; ++r) {
      if (r > 0 && s[order[r]] != s[order[r - 1]]) tie = r;
      st.rank[order[r]] = static_cast<float>(tie / last);
    }
    targets_.push_back(std::move(st));
    begin += t.frames;
  }
  return Ok{};
}

int ComposeCosts::target_at(int64_t frame) const {
  int i = 0;
  while (i + 1 < static_cast<int>(targets_.size()) &&
         frame >= targets_[i].reach.begin + targets_[i].reach.frames) {
    ++i;
  }
  return i;
}

// The largest velocity change over the two frames around the cut: the source's last frame and
// the destination's first, with the destination placed by the transition's alignment.
double ComposeCosts::velocity_jump(int32_t entry, int32_t node) const {
  const int32_t row = graph_->library->row[entry];
  const StyleGuide& guide = *options_->guide;
  const CanonicalMotion& a = guide.library_motions[graph_->node_clip(node)];
  const CanonicalMotion& b = guide.library_motions[table_->dst_clip[row]];
  const int i = graph_->node_frame(node), j = table_->dst_frame[row];
  const FloorTransform align{table_->theta[row], table_->x0[row], table_->z0[row]};
  double m = 0.0;
  for (int r = 0; r < kRoleCount; ++r) {
    const Role role = static_cast<Role>(r);
    const Vec3 a0 = a.position(i - 1, role), a1 = a.position(i, role);
    const Vec3 b1 = place(align, b.position(j + 1, role)),
               b2 = place(align, b.position(j + 2, role));
    m = std::max({m, (b1 - 2.0 * a1 + a0).norm(), (b2 - 2.0 * b1 + a1).norm()});
  }
  return m * a.fps;
}

void ComposeCosts::cut_terms(int32_t entry, int32_t node, ComposeCutTerms& terms) {
  const GraphLibrary& lib = *graph_->library;
  // The threshold in the paper's P the graph applied, so the robust normalisation's cut cost is
  // (1 − P_robust)/(1 − T_MG) as well.
  const double t_mg = std::min(applied_posture_threshold(graph_->params, lib), 1.0 - 1e-6);
  terms.cut = std::max(0.0, (1.0 - lib.posture[entry]) / (1.0 - t_mg));
  if (weighs_match_) {
    const std::array<double, kStyleComponentCount>& w = match_weights_;
    const double s = (w[0] * lib.s_body[entry] + w[1] * lib.s_effort[entry] +
                      w[2] * lib.s_shape[entry] + w[3] * lib.s_space[entry]) /
                     match_weight_sum_;
    terms.match = std::max(0.0, (1.0 - s) / (1.0 - match_threshold_));
  }
  float& v = velocity_[static_cast<size_t>(entry)];
  if (std::isnan(v)) {
    const double p95 = clip_p95_[static_cast<size_t>(graph_->node_clip(node))];
    const double jump = velocity_jump(entry, node);
    v = static_cast<float>(jump <= p95 ? 0.0 : 1.0 - p95 / jump);
  }
  terms.velocity = v;
}

ComposeMemory::ComposeMemory(std::span<const int32_t> frame_counts) {
  for (int32_t n : frame_counts) played_.emplace_back(static_cast<size_t>(n), kNever);
}

void ComposeMemory::play(const CompositionSegment& s, int64_t start) {
  std::vector<int64_t>& frames = played_[static_cast<size_t>(s.clip)];
  for (int32_t f = s.first; f <= s.last; ++f)
    frames[static_cast<size_t>(f)] = start + (f - s.first);
}

void ComposeMemory::take(const CutKey& t, int64_t time) {
  uses_[clip_pair_key(t.src_clip, t.dst_clip)].push_back({t, time});
}

double ComposeMemory::reuse(const CutKey& t, int64_t time, int near, double tau) const {
  const auto it = uses_.find(clip_pair_key(t.src_clip, t.dst_clip));
  if (it == uses_.end()) return 0.0;
  double sum = 0.0;
  for (const Use& u : it->second) {
    if (t.near(u.cut, near)) sum += std::exp(-static_cast<double>(time - u.time) / tau);
  }
  return sum;
}

}  // namespace ks::policy_detail
