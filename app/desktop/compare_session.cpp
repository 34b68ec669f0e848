#include "app/desktop/compare_session.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "app/desktop/dance_plan.h"
#include "core/eval/metrics.h"
#include "core/eval/repetition.h"
#include "core/io/plan_file.h"
#include "core/workflow/dance_duration.h"

namespace ks::desktop {
namespace {

std::string side_name(const CompareSideSpec& spec) {
  std::string name = spec.method == GraphMethod::mg ? "MG" : "LMA MG";
  if (spec.plan) {
    const std::string file = std::filesystem::path(spec.plan->path).filename().string();
    name += " · " + (file.empty() ? std::string("plan") : file);
  }
  return name + " · seed " + std::to_string(spec.seed);
}

const MotionGraph* side_graph(const DanceComposer& composer, const CompareSideSpec& spec,
                              std::string& problem) {
  if (!composer.has_graphs()) {
    problem = "the graphs are not built";
    return nullptr;
  }
  if (spec.method == GraphMethod::mg) return &composer.mg();
  if (!composer.has_lma()) {
    problem = "the LMA graph is not built: " + composer.lma_error();
    return nullptr;
  }
  return &composer.lma();
}

// Composes and bakes one side from `start` (clip −1: the policy's own start).
Result<CompareDancer> compose_side(const DanceComposer& composer, const CompareRequest& r,
                                   size_t side, const StartFrame& start) {
  const CompareSideSpec& spec = r.sides[side];
  const std::string where = side == 0 ? "left dancer: " : "right dancer: ";
  std::string problem;
  const MotionGraph* graph = side_graph(composer, spec, problem);
  if (graph == nullptr) return Error{where + problem};
  PolicyOptions options = r.policy;
  options.seed = spec.seed;
  options.start_clip = start.clip;
  options.start_frame = start.frame;
  options.guide = nullptr;
  options.plan = nullptr;
  DanceDurationOptions duration;
  duration.transitions = r.transitions;
  duration.seconds = r.seconds;
  BlendOptions blend = r.blend;
  std::optional<DesktopPlan> plan;
  ComposePlan allowed;
  if (spec.plan) {
    Result<DesktopPlan> resolved = resolve_desktop_plan(*spec.plan, composer);
    if (!resolved) return Error{where + resolved.error().message};
    plan = std::move(*resolved);
    const PlanSettings& set = plan->settings;
    if (spec.plan->policy) options.kind = set.dance.policy.kind;
    if (spec.plan->seed) options.seed = set.dance.policy.seed;
    if (set.dance.policy.start_clip >= 0) {
      options.start_clip = set.dance.policy.start_clip;
      options.start_frame = set.dance.policy.start_frame;
    }
    if (spec.plan->transitions || spec.plan->seconds) {
      duration.transitions = set.dance.transitions;
      duration.seconds = set.dance.seconds;
    }
    if (spec.plan->blend || !spec.plan->cut_blends.empty()) blend = set.blend;
    allowed.allowed = plan->plan.allowed;
    options.plan = options.kind == PolicyKind::compose ? &plan->plan : &allowed;
  }
  if (std::string p = composer.guide().problem(options.kind); !p.empty()) return Error{where + p};
  duration.policy = composer.guide().guided(options);
  Result<ComposedDance> dance = compose_for_duration(*graph, composer.table(), duration);
  if (!dance) return Error{where + dance.error().message};
  CompareDancer d;
  d.spec = spec;
  d.name = side_name(spec);
  d.policy = options.kind;
  d.blend = blend.window;
  d.composition = std::move(dance->composition);
  d.starts = segment_start_frames(d.composition);
  Result<Clip> baked = bake_composition(d.composition, composer.clips(), blend, d.name);
  if (!baked) return Error{where + baked.error().message};
  d.clip = std::move(*baked);
  return d;
}

}  // namespace

Status CompareSession::compose(const DanceComposer& composer, const CompareRequest& request) {
  std::string problem;
  const MotionGraph* a = side_graph(composer, request.sides[0], problem);
  const MotionGraph* b = a ? side_graph(composer, request.sides[1], problem) : nullptr;
  if (a == nullptr || b == nullptr) return Error{problem};
  // Both start from one frame both graphs keep, so the two dances begin with the same pose.
  const MotionGraph* graphs[] = {a, b};
  PolicyOptions start_rule = request.policy;
  start_rule.plan = nullptr;
  Result<StartFrame> start = common_start(graphs, request.sides[0].seed, &start_rule);
  if (!start) return Error{"no common start: " + start.error().message};
  std::array<CompareDancer, 2> made;
  for (size_t side = 0; side < 2; ++side) {
    Result<CompareDancer> d = compose_side(composer, request, side, *start);
    if (!d) return d.error();
    made[side] = std::move(*d);
  }
  dancers_ = std::move(made);
  ready_ = true;
  graph_version_ = composer.graph_version();
  return Ok{};
}

void CompareSession::clear() {
  dancers_ = {};
  ready_ = false;
  graph_version_ = -1;
}

int64_t CompareSession::frame_count() const {
  if (!ready_ || !dancers_[0].clip || !dancers_[1].clip) return 0;
  return std::min<int64_t>(dancers_[0].clip->frame_count, dancers_[1].clip->frame_count);
}

std::array<CompareSideSpec, 2> mg_and_lma_sides() {
  std::array<CompareSideSpec, 2> sides;
  sides[0].method = GraphMethod::mg;
  sides[1].method = GraphMethod::lmamg;
  return sides;
}

Result<std::array<CompareSideSpec, 2>> parse_compare_sides(const std::string& text) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    return Error{
        "--compare: expected two methods or plan files such as mg,lmamg or A.json,B.json, "
        "got '" +
        text + "'"};
  }
  std::array<CompareSideSpec, 2> sides;
  const std::string items[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (size_t k = 0; k < 2; ++k) {
    const std::string& item = items[k];
    if (item.size() > 5 && item.ends_with(".json")) {
      Result<PlanSpec> plan = read_plan_file(item);
      if (!plan) return plan.error();
      sides[k].method = GraphMethod::lmamg;
      if (plan->seed) sides[k].seed = *plan->seed;
      sides[k].plan = std::move(*plan);
      continue;
    }
    Result<GraphMethod> method = parse_graph_method(item);
    if (!method) return Error{"--compare: '" + item + "': " + method.error().message};
    sides[k].method = *method;
  }
  return sides;
}

void CompareSession::update_figures(int64_t frame, const DanceComposer& composer,
                                    std::span<const std::string> labels,
                                    const StyleWeights& weights) {
  if (!ready_) return;
  PolicyOptions read_style;
  read_style.kind = PolicyKind::compose;
  const StyleGuide* guide =
      composer.guide().ready() ? composer.guide().guided(read_style).guide : nullptr;
  for (CompareDancer& d : dancers_) {
    d.figures = figures_until(d.composition, d.starts, frame, labels, guide, weights);
  }
}

CompareFigures figures_until(const Composition& composition, std::span<const int64_t> starts,
                             int64_t frame, std::span<const std::string> labels,
                             const StyleGuide* guide, const StyleWeights& weights) {
  CompareFigures f;
  if (composition.empty() || starts.size() != composition.segments.size() + 1) return f;
  // The part played: the segments begun by `frame`, the last one cut at it.
  const int64_t at = std::clamp<int64_t>(frame, 0, starts.back() - 1);
  size_t segments = 1;
  while (segments < composition.segments.size() && starts[segments] <= at) ++segments;
  Composition played;
  played.segments.assign(composition.segments.begin(),
                         composition.segments.begin() + static_cast<std::ptrdiff_t>(segments));
  played.transitions.assign(
      composition.transitions.begin(),
      composition.transitions.begin() + static_cast<std::ptrdiff_t>(segments - 1));
  CompositionSegment& last = played.segments.back();
  last.last =
      static_cast<int32_t>(std::min<int64_t>(last.last, last.first + (at - starts[segments - 1])));
  f.cuts = static_cast<int>(played.transitions.size());
  f.repeat_share = score_repetition(played).repeat_share();
  // Labels of another library (one opened meanwhile) would not cover the dance's clips.
  bool labels_cover = !labels.empty();
  for (const CompositionSegment& seg : played.segments) {
    labels_cover &= seg.clip >= 0 && static_cast<size_t>(seg.clip) < labels.size();
  }
  if (labels_cover) {
    LabelCosts costs;
    std::map<std::string, int32_t> index;
    for (const std::string& label : labels) {
      if (label.empty()) {
        costs.clip_label.push_back(-1);
        continue;
      }
      const auto [it, added] = index.emplace(label, static_cast<int32_t>(index.size()));
      costs.clip_label.push_back(it->second);
    }
    costs.label_count = static_cast<int32_t>(index.size());
    costs.distance.assign(index.size() * index.size(), 0.0);
    if (validate_label_costs(costs, costs.clip_label.size())) {
      const TransitionScore s = score_transitions(played, costs);
      f.labelled = s.labelled;
      f.same_style_share = s.same_label_share();
    }
  }
  if (guide != nullptr) {
    if (Result<double> drift = style_drift(played, *guide, weights); drift) {
      f.has_drift = true;
      f.drift = *drift;
    }
  }
  return f;
}

}  // namespace ks::desktop
