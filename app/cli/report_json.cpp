// The JSON printed by graph, eval and synth, behind the plain report structs of the commands'
// headers (analyze and info write their smaller objects in their own files).

#include <nlohmann/json.hpp>

#include "app/cli/composition_output.h"
#include "app/cli/eval_command.h"
#include "app/cli/graph_command.h"
#include "core/io/transition_json.h"

namespace ks::cli {

namespace {

using ordered_json = nlohmann::ordered_json;

// One line, with invalid UTF-8 in names replaced rather than failing.
std::string one_line(const ordered_json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The sliders: {"method", "tmg", "posture_norm", "tlma", "weights": [b, e, s, p]}.
ordered_json graph_params_json(const GraphParams& params) {
  return {{"method", graph_method_name(params.method)},
          {"tmg", params.t_mg},
          {"posture_norm", posture_normalisation_name(params.posture_norm)},
          {"tlma", params.t_lma},
          {"weights", params.weights.w}};
}

ordered_json stats_json(const GraphStats& s) {
  return {{"passing", s.passing},
          {"unplayable", s.unplayable},
          {"edges", s.transitions_kept},
          {"edges_removed", s.transitions_removed},
          {"continuity_edges", s.continuity_kept},
          {"scc_frames", s.frames_kept},
          {"frames_removed", s.frames_removed},
          {"segments", s.segments},
          {"cyclic_components", s.cyclic_components},
          {"coverage", s.coverage}};
}

// The policy counters summed over a method's runs (novelty skips with the novelty memory on).
ordered_json policy_totals_json(const MethodEvaluation& m, bool novelty) {
  PolicyStats total;
  for (const PolicyStats& s : m.stats) {
    total.recent_skips += s.recent_skips;
    total.early_takes += s.early_takes;
    total.recent_fallbacks += s.recent_fallbacks;
    total.same_clip_fallbacks += s.same_clip_fallbacks;
    total.novelty_skips += s.novelty_skips;
  }
  ordered_json j = {{"recent_skips", total.recent_skips},
                    {"early_takes", total.early_takes},
                    {"recent_fallbacks", total.recent_fallbacks},
                    {"same_clip_fallbacks", total.same_clip_fallbacks}};
  if (novelty) j["novelty_skips"] = total.novelty_skips;
  return j;
}

// A figure that may be missing, as a number or null.
ordered_json figure_json(const std::optional<double>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

ordered_json smoothness_json(const SmoothnessScore& s) {
  return {{"transitions", s.transitions},
          {"median", s.median},
          {"p95", s.p95},
          {"max", s.max},
          {"share_above_clip_p95", s.share_above_clip_p95},
          {"share_above_clip_window_p95", s.share_above_clip_window_p95}};
}

ordered_json method_json(const MethodEvaluation& m, const ClipLabels& labels, bool novelty) {
  ordered_json per_label = ordered_json::object();
  for (size_t l = 0; l < labels.names.size(); ++l) {
    const LabelEdgeShare& p = m.edges.per_label[l];
    per_label[labels.names[l]] = {{"edges", p.edges},
                                  {"same_label", p.same_label},
                                  {"share", p.share()},
                                  {"chance", p.chance}};
  }
  ordered_json run_costs = ordered_json::array();
  for (const TransitionScore& s : m.scores) run_costs.push_back(s.cost());
  ordered_json run_repeat = ordered_json::array(), run_longest = ordered_json::array(),
               run_short = ordered_json::array();
  for (const RepetitionScore& r : m.repetition) {
    run_repeat.push_back(r.repeat_share());
    run_longest.push_back(r.longest_repeat_s());
    run_short.push_back(r.short_segment_share());
  }
  const GraphStats& g = m.graph.stats;
  const auto [drift, drift_sd] = mean_and_sd(m.drift);
  return {
      {"cost", m.summary.cost},
      {"cost_sd", m.summary.cost_sd},
      {"same_label_share", m.summary.same_label_share},
      {"same_label_share_sd", m.summary.same_label_share_sd},
      {"edge_same_label_share", m.edges.same_label_share()},
      {"edges", g.transitions_kept},
      {"edge_chance", m.edges.chance},
      {"edge_cost", m.edges.cost()},
      {"edges_cross_clip", m.edges.cross_clip_edges},
      {"edges_passing", g.passing},
      {"frames_kept", g.frames_kept},
      {"coverage", g.coverage},
      {"run_costs", run_costs},
      {"drift", drift},
      {"drift_sd", drift_sd},
      {"run_drifts", m.drift},
      {"transitions", m.summary.transitions},
      {"within_clip_share", m.summary.within_clip_share},
      {"cross_clip_same_label_share", m.summary.cross_clip_same_label_share},
      {"distinct_transition_share", m.summary.distinct_transition_share},
      {"distinct_clips", m.summary.distinct_clips},
      {"repeat_share", m.summary.repeat_share},
      {"longest_repeat_s", m.summary.longest_repeat_s},
      {"short_segment_share", m.summary.short_segment_share},
      {"run_repeat_shares", run_repeat},
      {"run_longest_repeat_s", run_longest},
      {"run_short_segment_shares", run_short},
      {"policy", policy_totals_json(m, novelty)},
      {"smoothness", smoothness_json(m.smoothness)},
      {"per_label", per_label},
  };
}

ordered_json labels_json(const EvalReport& r) {
  ordered_json counts = ordered_json::object();
  for (size_t l = 0; l < r.labels.names.size(); ++l) {
    counts[r.labels.names[l]] = r.labels.label_clip_count[l];
  }
  return {{"count", r.labels.names.size()},
          {"clips", counts},
          {"unlabelled", r.labels.unlabelled},
          {"unmatched_entries", r.labels.unmatched_entries},
          {"unused_distance_labels", r.figures.unused_distance_labels},
          {"distances", r.figures.distances}};
}

// The by-example divergence: the example, its schedule and each method's runs.
ordered_json divergence_json(const EvalOptions& o, const EvalReport& r) {
  ordered_json schedule = ordered_json::array();
  for (size_t i = 0; i < r.schedule->label.size(); ++i) {
    schedule.push_back({{"label", r.labels.names[r.schedule->label[i]]},
                        {"from_frame", r.schedule->start_frame[i]}});
  }
  ordered_json d = {{"example", *o.example.example_path},
                    {"frames", r.example_frames},
                    {"transitions", r.evaluation.example_transitions},
                    {"schedule", schedule}};
  for (int m = 0; m < r.evaluation.method_count; ++m) {
    const MethodEvaluation& e = r.evaluation.methods[m];
    d[graph_method_name(kEvaluationMethods[m])] = {{"divergence", r.divergence[m].first},
                                                   {"sd", r.divergence[m].second},
                                                   {"runs", e.divergence},
                                                   {"scored", e.divergence_scored}};
  }
  return d;
}

// The plan: its file, length and targets, and why plan adherence is null where it is.
ordered_json plan_json(const EvalOptions& o, const EvalReport& r) {
  ordered_json targets = ordered_json::array();
  for (const EvalPlanTarget& t : r.plan_targets) {
    targets.push_back({{"name", t.name},
                       {"from_frame", t.from_frame},
                       {"frames", t.frames},
                       {"label", t.label.empty() ? ordered_json(nullptr) : ordered_json(t.label)},
                       {"own", t.own}});
  }
  return {{"path", o.plan->path},
          {"seconds", o.seconds ? ordered_json(*o.seconds) : ordered_json(nullptr)},
          {"targets", targets},
          {"note", r.plan_note.empty() ? ordered_json(nullptr) : ordered_json(r.plan_note)}};
}

// A method's plan figures: plan adherence (mean, and each run's), targets on time.
void add_plan_figures(const EvalReport& r, int m, ordered_json& method) {
  ordered_json runs = ordered_json::array();
  for (const PlanAdherence& a : r.evaluation.methods[m].adherence) {
    runs.push_back(a.scored > 0 ? ordered_json(a.share()) : ordered_json(nullptr));
  }
  method["plan_adherence"] = figure_json(r.plan_adherence[m]);
  method["run_plan_adherence"] = std::move(runs);
  method["targets_on_time"] = figure_json(r.targets_on_time[m]);
}

}  // namespace

std::string eval_json(const EvalOptions& o, const EvalReport& r) {
  const Evaluation& ev = r.evaluation;
  const auto& m = ev.methods;
  const bool has27 = ev.method_count > 2;
  const bool novelty = o.policy.novelty_memory > 0;
  ordered_json j = {
      {"library", r.library},
      {"clips", r.clip_names.size()},
      {"params", graph_params_json(o.params)},
      {"policy", policy_name(o.policy.kind)},
      {"protocol", protocol_name(o.protocol)},
      {"style_target", style_target_name(o.policy.compose.style_target)},
      {"min_segment", o.policy.min_segment},
      {"runs", o.runs},
      {"transitions", o.transitions},
      {"seed", o.seed},
      {"blend", o.blend},
      {"labels", labels_json(r)},
      {"chance_same_label_share", r.figures.chance},
      {"style_rank", {{"same_label", r.style_rank.same_label}, {"clips", r.style_rank.clips}}},
      {"style_rank_residual",
       {{"same_label", r.style_rank_residual.same_label}, {"clips", r.style_rank_residual.clips}}},
      {"mg", method_json(m[0], r.labels, novelty)},
      {"lmamg", method_json(m[1], r.labels, novelty)},
      {"lmamg27", has27 ? method_json(m[2], r.labels, novelty) : nullptr},
      {"edge_reduction", r.figures.edge_reduction},
      {"edge_reduction_kept", r.figures.edge_reduction_kept},
      {"edge_reduction_lmamg27", r.figures.edge_reduction_lmamg27},
      {"stretch",
       {{"frames", kEvaluationStretchFrames},
        {"mg", m[0].stretch_edges},
        {"lmamg", m[1].stretch_edges},
        {"lmamg27", has27 ? ordered_json(m[2].stretch_edges) : ordered_json(nullptr)},
        {"reduction", r.stretch_reduction}}},
      {"smoothness_clip_p95", r.clip_p95},
      {"smoothness_clip_window_p95", r.clip_window_p95},
      {"starts", ordered_json::array()},
  };
  for (const StartFrame& s : ev.starts) {
    j["starts"].push_back({{"clip", r.clip_names[s.clip]}, {"frame", s.frame}});
  }
  if (r.schedule) j["divergence"] = divergence_json(o, r);
  if (novelty) j["novelty_memory"] = o.policy.novelty_memory;
  if (o.plan) {
    j["plan"] = plan_json(o, r);
    if (o.seconds) j["transitions"] = nullptr;  // the runs' length is the plan's seconds
    for (int k = 0; k < ev.method_count; ++k) {
      add_plan_figures(r, k, j[graph_method_name(kEvaluationMethods[k])]);
    }
  }
  if (r.music) {
    j["music"] = eval_music_json(*o.music, *r.music);
    for (int k = 0; k < ev.method_count; ++k) {
      j[graph_method_name(kEvaluationMethods[k])]["music"] = method_music_json(*r.music, k);
    }
  }
  return one_line(j);
}

std::string graph_json(const GraphOptions& o, const GraphReport& r) {
  const GraphStats& a = r.mg;
  const GraphStats& b = r.lmamg;
  ordered_json j = {
      {"candidates", a.candidates},
      {"mg_edges", a.transitions_kept},
      {"lmamg_edges", b.transitions_kept},
      {"lmamg27_edges", nullptr},
      {"mg_scc_frames", a.frames_kept},
      {"lmamg_scc_frames", b.frames_kept},
      {"lmamg27_scc_frames", nullptr},
      {"total_frames", a.frames_total},
      {"valid_frames", a.frames_valid},
      {"mg_coverage", a.coverage},
      {"lmamg_coverage", b.coverage},
      {"rebuild_ms", r.rebuild_ms},
      {"rebuild_ms_max", r.rebuild_ms_max},
      {"rebuilds", r.rebuilds},
      {"open_ms", r.open_ms},
      {"open_breakdown_ms",
       {{"cache", r.cache_ms}, {"index", r.index_ms}, {"first_graph", r.first_build_ms}}},
      {"clips", r.clips},
      {"mg", stats_json(a)},
      {"lmamg", stats_json(b)},
      {"lmamg27", nullptr}};
  j["params"] = graph_params_json(o.params);
  j["params"].erase("method");  // every method is built
  if (r.lmamg27) {
    j["lmamg27_edges"] = r.lmamg27->transitions_kept;
    j["lmamg27_scc_frames"] = r.lmamg27->frames_kept;
    j["lmamg27"] = stats_json(*r.lmamg27);
  }
  return one_line(j);
}

namespace {

// What the composer reports of its run: each cut's terms, long replays, the schedule's targets
// and where the plan's musts begin.
ordered_json compose_stats_json(const SynthDescription& d) {
  ordered_json out;
  nlohmann::json terms = nlohmann::json::array();
  for (const ComposeCutTerms& t : d.stats.cut_terms) {
    terms.push_back({{"style", t.style},
                     {"replay", t.replay},
                     {"reuse", t.reuse},
                     {"cut", t.cut},
                     {"velocity", t.velocity},
                     {"length", t.length},
                     {"long_replay", t.long_replay},
                     {"must", t.must},
                     {"total", t.total}});
  }
  out["cut_terms"] = std::move(terms);
  out["long_replays"] = d.stats.long_replays;
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetReach& t : d.stats.targets) {
    targets.push_back({{"name", t.name},
                       {"begin_frame", t.begin},
                       {"frames", t.frames},
                       {"reached_frame", t.reached},
                       {"on_time", t.on_time()}});
  }
  out["targets"] = std::move(targets);
  nlohmann::json musts = nlohmann::json::array();
  for (size_t k = 0; k < d.stats.must_starts.size() && d.policy.plan; ++k) {
    musts.push_back(
        {{"name", d.policy.plan->must[k].name}, {"dance_frame", d.stats.must_starts[k]}});
  }
  out["musts"] = std::move(musts);
  return out;
}

}  // namespace

std::string synth_json(const SynthDescription& d) {
  const std::vector<LibraryClip>& clips = d.library.analysis.clips;
  ordered_json segments = ordered_json::array();
  for (const CompositionSegment& s : d.composition.segments) {
    segments.push_back({{"clip", s.clip},
                        {"name", clips[s.clip].name},
                        {"path", clips[s.clip].path},
                        {"first", s.first},
                        {"last", s.last}});
    if (clips[s.clip].mirror) segments.back()["mirror"] = true;  // the file's mirrored copy
  }
  const GraphParams& p = d.params;
  const PolicyOptions& o = d.policy;
  const int64_t frames = d.composition.frame_count();
  ordered_json out = {{"library", d.library.path},
                      {"method", graph_method_name(p.method)},
                      {"policy", policy_name(o.kind)},
                      {"seed", o.seed},
                      {"params",
                       {{"tmg", p.t_mg},
                        {"tlma", p.t_lma},
                        {"weights", p.weights.w},
                        {"min_interval", o.min_interval},
                        {"max_interval", o.max_interval},
                        {"avoid_recent", o.avoid_recent},
                        {"lookahead", o.lookahead},
                        {"min_segment", o.min_segment},
                        {"blend", d.blend.window},
                        {"beam_width", o.beam_width}}},
                      {"fps", 30},
                      {"frames", frames},
                      {"seconds", frames / 30.0},
                      {"segments", std::move(segments)},
                      {"transitions", transitions_json(d.composition)},
                      {"stats",
                       {{"transitions", d.composition.transitions.size()},
                        {"recent_skips", d.stats.recent_skips},
                        {"early_takes", d.stats.early_takes},
                        {"recent_fallbacks", d.stats.recent_fallbacks},
                        {"same_clip_fallbacks", d.stats.same_clip_fallbacks},
                        {"graph_edges", d.graph.transitions_kept},
                        {"graph_scc_frames", d.graph.frames_kept},
                        {"graph_total_frames", d.graph.frames_total}}}};
  for (const CutBlend& c : d.blend.cuts)
    out["params"]["cut_blends"].push_back({{"cut", c.cut}, {"window", c.window}});
  if (o.novelty_memory > 0) {
    out["params"]["novelty_memory"] = o.novelty_memory;
    out["stats"]["novelty_skips"] = d.stats.novelty_skips;
  }
  if (!d.example.empty()) out["example"] = d.example;
  if (!d.stats.example_frames.empty()) out["stats"]["example_frames"] = d.stats.example_frames;
  if (!d.stats.guide_scores.empty()) out["stats"]["guide_scores"] = d.stats.guide_scores;
  if (o.kind == PolicyKind::global) out["stats"]["total_drift"] = d.stats.total_drift;
  if (o.kind == PolicyKind::compose) {
    const ComposeWeights& w = o.compose.weights;
    out["params"]["compose"] = {{"style", w.style},
                                {"replay", w.replay},
                                {"reuse", w.reuse},
                                {"cut", w.cut},
                                {"match", w.match},
                                {"velocity", w.velocity},
                                {"length", w.length},
                                {"horizon", o.compose.horizon},
                                {"style_aware", o.compose.style_aware},
                                {"style_target", style_target_name(o.compose.style_target)}};
    out["stats"].update(compose_stats_json(d));
  }
  return out.dump(2);
}

}  // namespace ks::cli
