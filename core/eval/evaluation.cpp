#include "core/eval/evaluation.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "core/motion/joint_map.h"
#include "core/synthesis/dance_length.h"

namespace ks {
namespace {

// Mean forced interval of the policies (80 … 100 frames): an example of F frames is followed
// for F / 90 transitions (3600 frames: 40, the paper's "about 39").
constexpr int64_t kMeanInterval = 90;

constexpr int kMethodCount = static_cast<int>(kEvaluationMethods.size());

std::string named(const std::string& name, const std::string& message) {
  return name.empty() ? message : name + ": " + message;
}

MethodFigures figures(const MethodEvaluation& m, size_t label_count) {
  MethodFigures f;
  f.cost = m.summary.cost;
  f.cost_sd = m.summary.cost_sd;
  f.same_label_share = m.summary.same_label_share;
  f.distinct_transition_share = m.summary.distinct_transition_share;
  f.repeat_share = m.summary.repeat_share;
  f.longest_repeat_s = m.summary.longest_repeat_s;
  f.short_segment_share = m.summary.short_segment_share;
  f.edge_same_label_share = m.edges.same_label_share();
  f.edge_chance = m.edges.chance;
  f.edges = m.graph.stats.transitions_kept;
  f.edges_passing = m.graph.stats.passing;
  std::tie(f.drift, f.drift_sd) = mean_and_sd(m.drift);
  for (size_t l = 0; l < label_count && l < m.edges.per_label.size(); ++l) {
    f.label_edges.push_back(m.edges.per_label[l].edges);
    f.label_edge_share.push_back(m.edges.per_label[l].share());
  }
  return f;
}

}  // namespace

const char* protocol_name(EvaluationProtocol protocol) {
  return protocol == EvaluationProtocol::paper ? "paper" : "product";
}

Result<EvaluationProtocol> parse_protocol(const std::string& name) {
  for (EvaluationProtocol p : {EvaluationProtocol::product, EvaluationProtocol::paper}) {
    if (name == protocol_name(p)) return p;
  }
  return Error{"unknown protocol '" + name + "' (expected product or paper)"};
}

PolicyOptions protocol_policy(EvaluationProtocol protocol, PolicyOptions policy) {
  if (protocol == EvaluationProtocol::paper) {
    policy.same_clip = true;
    policy.avoid_recent = 0;
  }
  return policy;
}

Result<LabelCosts> make_label_costs(const ClipLabels& labels, const LabelDistances& table,
                                    size_t clip_count) {
  Result<std::vector<double>> matrix = label_distance_matrix(table, labels.names);
  if (!matrix) return matrix.error();
  LabelCosts costs;
  costs.clip_label = labels.clip_label;
  costs.label_count = static_cast<int32_t>(labels.names.size());
  costs.distance = std::move(*matrix);
  if (Status s = validate_label_costs(costs, clip_count); !s) return s.error();
  return costs;
}

std::pair<double, double> mean_and_sd(std::span<const double> v) {
  double mean = 0.0, ss = 0.0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0};
}

namespace {

// What makes an input unusable, before any work.
Status check_input(const EvaluationInput& in) {
  if (in.candidates == nullptr || in.guide == nullptr || in.costs == nullptr) {
    return Error{"evaluation: the candidate table, style guide and label costs are required"};
  }
  if (in.runs < 1 || (in.frames <= 0 && in.transitions < 1) || in.blend < 1) {
    return Error{"evaluation: runs, transitions and the blend window must be at least 1"};
  }
  if (in.example != nullptr && in.schedule == nullptr) {
    return Error{"evaluation: an example needs its label schedule"};
  }
  if (in.canonical.size() != in.frame_counts.size()) {
    return Error{named(in.library_name, "the canonical motions do not match the clips")};
  }
  return Ok{};
}

// The graphs of the methods at the shared sliders and each run's common start. LMA MG* drops
// SPACE: with SPACE-only weights it has no weight left and is left out.
Status build_graphs(const EvaluationInput& in, ThreadPool& pool, Evaluation& ev) {
  MotionGraphBuilder builder(&pool);
  if (Status s = builder.set_library(*in.candidates, in.frame_counts); !s) {
    return Error{named(in.library_name, s.error().message)};
  }
  GraphParams p27 = in.params;
  p27.method = GraphMethod::lmamg27;
  ev.method_count = validate_graph_params(p27).ok() ? kMethodCount : kMethodCount - 1;
  for (int m = 0; m < ev.method_count; ++m) {
    if (cancel_requested(in.cancel)) {
      ev.cancelled = true;
      return Ok{};
    }
    GraphParams p = in.params;
    p.method = kEvaluationMethods[m];
    if (Status s = builder.build(p, ev.methods[m].graph); !s) return s.error();
    ev.methods[m].runs.resize(in.runs);
    ev.methods[m].stats.resize(in.runs);
  }
  const MotionGraph* all_graphs[kMethodCount] = {&ev.methods[0].graph, &ev.methods[1].graph,
                                                 &ev.methods[2].graph};
  const std::span<const MotionGraph* const> graphs(all_graphs, ev.method_count);
  ev.starts.resize(in.runs);
  for (int64_t r = 0; r < in.runs; ++r) {
    Result<StartFrame> s = common_start(graphs, static_cast<uint64_t>(in.seed + r), &in.policy);
    const bool given = in.policy.start_clip >= 0 && !in.start_source.empty();
    if (!s) return Error{named(given ? in.start_source : in.library_name, s.error().message)};
    ev.starts[r] = *s;
  }
  return Ok{};
}

// Calls `run(m, r)` for every method m and run r, one pool item each writing its own slot;
// `run` returns why it failed, or "". A cancel sets ev.cancelled; else the first failure is
// returned, named.
template <class Run>
Status each_method_run(ThreadPool& pool, const EvaluationInput& in, StageProgress* progress,
                       const std::string& name, Evaluation& ev, const Run& run) {
  const int64_t runs = in.runs;
  std::vector<std::string> failures(ev.method_count * runs);
  const bool done = pool.parallel_for(
      ev.method_count * runs,
      [&](int64_t item, int) { failures[item] = run(static_cast<int>(item / runs), item % runs); },
      in.cancel, progress);
  if (!done) {
    ev.cancelled = true;
    return Ok{};
  }
  for (const std::string& f : failures) {
    if (!f.empty()) return Error{named(name, f)};
  }
  return Ok{};
}

// The runs, from the common starts.
Status run_dances(const EvaluationInput& in, const PolicyOptions& policy, ThreadPool& pool,
                  Evaluation& ev) {
  return each_method_run(
      pool, in, in.progress, in.library_name, ev, [&](int m, int64_t r) -> std::string {
        PolicyOptions o = policy;
        o.seed = static_cast<uint64_t>(in.seed + r);
        if (o.kind != PolicyKind::example) {  // example starts where its first window fits
          o.start_clip = ev.starts[r].clip;
          o.start_frame = ev.starts[r].frame;
        }
        const MotionGraph& g = ev.methods[m].graph;
        PolicyStats* stats = &ev.methods[m].stats[r];
        Result<Composition> c =
            in.frames > 0 ? compose_frames(g, *in.candidates, o, in.frames, stats)
                          : compose(g, *in.candidates, o, static_cast<int>(in.transitions), stats);
        if (!c) return c.error().message;
        ev.methods[m].runs[r] = std::move(*c);
        return {};
      });
}

// By-example divergence: the example policy, R runs per method, for the example's length.
Status follow_example(const EvaluationInput& in, const PolicyOptions& policy, ThreadPool& pool,
                      Evaluation& ev) {
  for (int m = 0; m < ev.method_count; ++m) {
    ev.methods[m].divergence.assign(in.runs, 0.0);
    ev.methods[m].divergence_scored.assign(in.runs, 0);
  }
  ev.example_transitions = std::max<int64_t>(1, in.example->frame_count / kMeanInterval);
  return each_method_run(
      pool, in, nullptr, in.example_name, ev, [&](int m, int64_t r) -> std::string {
        PolicyOptions o = policy;
        o.kind = PolicyKind::example;
        o.seed = static_cast<uint64_t>(in.seed + r);
        Result<Composition> c = compose(ev.methods[m].graph, *in.candidates, o,
                                        static_cast<int>(ev.example_transitions));
        if (!c) return c.error().message;
        MethodEvaluation& me = ev.methods[m];
        me.divergence[r] =
            example_divergence(*c, *in.costs, *in.schedule, *in.guide, &me.divergence_scored[r]);
        return {};
      });
}

// Smoothness reference: per-frame velocity changes inside every library clip. A cut's figure is
// the largest change over blend + 2 frames (cut − 1 … cut + blend), so clips are also summarised
// by their largest change over stretches of that length. Returns the clips' joint positions.
std::vector<std::vector<Vec3>> clip_reference(const EvaluationInput& in, Evaluation& ev) {
  std::vector<std::vector<Vec3>> clip_positions;
  for (const CanonicalMotion& cm : in.canonical) {
    clip_positions.push_back(cm.positions);
    const std::vector<double> v = velocity_changes(cm.positions, kRoleCount, 30.0);
    if (v.size() <= 2) continue;
    const std::span<const double> inner(v.data() + 1, v.size() - 2);
    ev.clip_changes.insert(ev.clip_changes.end(), inner.begin(), inner.end());
    const std::vector<double> w = window_maxima(inner, in.blend + 2);
    ev.clip_window_maxima.insert(ev.clip_window_maxima.end(), w.begin(), w.end());
  }
  return clip_positions;
}

// Scores one method's runs: labels, smoothness, drift, edges and the C-45 stretch.
Status score_method(const EvaluationInput& in, const std::vector<std::vector<Vec3>>& positions,
                    const Evaluation& ev, MethodEvaluation& m) {
  std::vector<double> jumps;
  for (const Composition& c : m.runs) {
    m.scores.push_back(score_transitions(c, *in.costs));
    m.repetition.push_back(score_repetition(c));
    const std::vector<Vec3> dance = dance_positions(c, positions, kRoleCount, in.blend);
    const std::vector<double> changes = velocity_changes(dance, kRoleCount, 30.0);
    const std::vector<double> j = transition_jumps(c, changes, in.blend);
    jumps.insert(jumps.end(), j.begin(), j.end());
  }
  m.summary = summarize_runs(m.scores, m.repetition);
  if (const ComposePlan* plan = in.policy.plan) {
    for (const Composition& c : m.runs) {
      m.adherence.push_back(score_plan_adherence(c, plan->schedule, in.costs->clip_label));
    }
  }
  const StyleWeights weights = guide_weights(m.graph.params);
  for (const Composition& c : m.runs) {
    Result<double> d = style_drift(c, *in.guide, weights);
    if (!d) return Error{named(in.library_name, d.error().message)};
    m.drift.push_back(*d);
  }
  m.edges = score_graph_edges(m.graph, *in.costs);
  m.smoothness = score_smoothness(jumps, ev.clip_changes, ev.clip_window_maxima);
  m.stretch_edges = transitions_along(m.graph, ev.methods[0].runs[0], 0, kEvaluationStretchFrames);
  return Ok{};
}

}  // namespace

Result<Evaluation> run_evaluation(const EvaluationInput& in) {
  if (Status s = check_input(in); !s) return s.error();
  PolicyOptions policy = protocol_policy(in.protocol, in.policy);
  policy.guide = in.guide;
  ThreadPool& pool = in.pool != nullptr ? *in.pool : shared_thread_pool();
  Evaluation ev;
  if (Status s = build_graphs(in, pool, ev); !s) return s.error();
  if (ev.cancelled) return ev;
  if (Status s = run_dances(in, policy, pool, ev); !s) return s.error();
  if (ev.cancelled) return ev;
  if (in.example != nullptr) {
    if (Status s = follow_example(in, policy, pool, ev); !s) return s.error();
    if (ev.cancelled) return ev;
  }
  const std::vector<std::vector<Vec3>> positions = clip_reference(in, ev);
  for (int m = 0; m < ev.method_count; ++m) {
    if (cancel_requested(in.cancel)) {
      ev.cancelled = true;
      return ev;
    }
    MethodEvaluation& method = ev.methods[m];
    if (Status s = score_method(in, positions, ev, method); !s) return s.error();
  }
  return ev;
}

EvaluationFigures evaluation_figures(const Evaluation& evaluation, const ClipLabels& labels,
                                     const LabelCosts& costs, const LabelDistances& table, int runs,
                                     int transitions) {
  EvaluationFigures out;
  out.method_count = evaluation.method_count;
  for (int m = 0; m < evaluation.method_count; ++m) {
    out.methods[m] = figures(evaluation.methods[m], labels.names.size());
  }
  out.chance = same_label_chance(costs);
  const GraphStats& mg = evaluation.methods[0].graph.stats;
  const GraphStats& lma = evaluation.methods[1].graph.stats;
  out.edge_reduction = edge_reduction(mg.passing, lma.passing);
  out.edge_reduction_kept = edge_reduction(mg.transitions_kept, lma.transitions_kept);
  out.edge_reduction_lmamg27 =
      evaluation.method_count > 2
          ? edge_reduction(mg.passing, evaluation.methods[2].graph.stats.passing)
          : 0.0;
  out.label_names = labels.names;
  out.label_clips = labels.label_clip_count;
  const EdgeLabelScore& edges = evaluation.methods[0].edges;
  for (size_t l = 0; l < labels.names.size(); ++l) {
    out.label_chance.push_back(l < edges.per_label.size() ? edges.per_label[l].chance : 0.0);
  }
  for (int32_t l : labels.clip_label) {
    out.clip_labels.push_back(l >= 0 ? labels.names[l] : std::string());
  }
  out.unlabelled = labels.unlabelled;
  out.unmatched_entries = labels.unmatched_entries;
  out.unused_distance_labels = unused_table_labels(table, labels.names);
  out.distances = table.source.empty() ? "0/1" : table.source;
  out.runs = runs;
  out.transitions = transitions;
  return out;
}

}  // namespace ks
