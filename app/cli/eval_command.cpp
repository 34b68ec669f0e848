// kinesphere-cli eval: the paper's evaluation (LMA_SPEC §10) of MG, LMA MG and LMA MG* on an
// analysed library, with style labels from file names or a CSV.
//
// Every run r (0 … R − 1) of every method uses seed + r for the policy and starts from the same
// frame, drawn with seed + r among the frames kept in all three graphs, so the methods are
// compared from the same start. Runs are independent items on the shared pool, each writing its
// own slot, so the figures do not depend on the thread count.

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/graph_options.h"
#include "core/eval/evaluation.h"
#include "core/eval/label_distance.h"
#include "core/eval/metrics.h"
#include "core/eval/style_labels.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/clip_loader.h"
#include "core/motion/joint_map.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/transition_blend.h"

namespace ks::cli {

namespace {

constexpr const char* kUsage =
    "usage: eval LIB.ksa --labels regex:PATTERN|LABELS.csv [--distances CSV] [--runs R] "
    "[--transitions N] [--seed S] [--policy highest|random|global|example] [--tmg X] "
    "[--tlma X] [--weights b,e,s,p] [--blend K] [--beam N] [--threads N] "
    "[--example FILE.bvh [--example-labels SPEC|label@frame,...]] [--json]";

constexpr auto& kMethods = kEvaluationMethods;
constexpr int kMethodCount = 3;
constexpr int64_t kStretchFrames = kEvaluationStretchFrames;

int usage_error(const std::string& message) {
  std::fprintf(stderr, "kinesphere-cli eval: %s\n", message.c_str());
  return 2;
}

int error(const std::string& message) {
  std::fprintf(stderr, "kinesphere-cli eval: %s\n", message.c_str());
  return 1;
}

// Reads a whole number option in [lo, hi]; false (after printing) on anything else.
bool read_count(const ParsedArgs& parsed, const std::string& option, double lo, double hi,
                int64_t& out) {
  const auto text = parsed.get(option);
  if (!text) return true;
  double v = 0;
  if (!parse_number("eval", option, *text, v)) return false;
  if (v < lo || v > hi || v != std::floor(v)) {
    std::fprintf(stderr, "kinesphere-cli eval: %s must be a whole number from %.0f to %.0f\n",
                 option.c_str(), lo, hi);
    return false;
  }
  out = static_cast<int64_t>(v);
  return true;
}

nlohmann::ordered_json method_json(const MethodEvaluation& m, const ClipLabels& labels) {
  nlohmann::ordered_json per_label = nlohmann::ordered_json::object();
  for (size_t l = 0; l < labels.names.size(); ++l) {
    const LabelEdgeShare& p = m.edges.per_label[l];
    per_label[labels.names[l]] = {{"edges", p.edges},
                                  {"same_label", p.same_label},
                                  {"share", p.share()},
                                  {"chance", p.chance}};
  }
  PolicyStats total;
  for (const PolicyStats& s : m.stats) {
    total.transitions += s.transitions;
    total.recent_skips += s.recent_skips;
    total.early_takes += s.early_takes;
    total.recent_fallbacks += s.recent_fallbacks;
    total.same_clip_fallbacks += s.same_clip_fallbacks;
  }
  nlohmann::ordered_json run_costs = nlohmann::ordered_json::array();
  for (const TransitionScore& s : m.scores) run_costs.push_back(s.cost());
  const GraphStats& g = m.graph.stats;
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
      {"drift", mean_and_sd(m.drift).first},
      {"drift_sd", mean_and_sd(m.drift).second},
      {"run_drifts", m.drift},
      {"transitions", m.summary.transitions},
      {"distinct_transition_share", m.summary.distinct_transition_share},
      {"distinct_clips", m.summary.distinct_clips},
      {"policy",
       {{"recent_skips", total.recent_skips},
        {"early_takes", total.early_takes},
        {"recent_fallbacks", total.recent_fallbacks},
        {"same_clip_fallbacks", total.same_clip_fallbacks}}},
      {"smoothness",
       {{"transitions", m.smoothness.transitions},
        {"median", m.smoothness.median},
        {"p95", m.smoothness.p95},
        {"max", m.smoothness.max},
        {"share_above_clip_p95", m.smoothness.share_above_clip_p95},
        {"share_above_clip_window_p95", m.smoothness.share_above_clip_window_p95}}},
      {"per_label", per_label},
  };
}

}  // namespace

int eval_command(const Args& args) {
  std::set<std::string> valued = graph_option_names(false);
  valued.insert({"--labels", "--distances", "--runs", "--transitions", "--seed", "--policy",
                 "--blend", "--beam", "--threads", "--example", "--example-labels"});
  auto parsed = parse_args("eval", args, {"--json"}, valued);
  if (!parsed) return 2;
  const auto label_spec = parsed->get("--labels");
  if (parsed->positional.size() != 1 || !label_spec) return usage_error(kUsage);

  GraphParams params;
  if (!read_graph_options("eval", *parsed, params)) return 2;
  int64_t runs = 3, transitions = 1000, seed = 1, blend = BlendOptions{}.window, threads = 0,
          beam = PolicyOptions{}.beam_width;
  if (!read_count(*parsed, "--runs", 1, 1000, runs) ||
      !read_count(*parsed, "--transitions", 1, 1e6, transitions) ||
      !read_count(*parsed, "--seed", 0, 9007199254740992.0, seed) ||
      !read_count(*parsed, "--blend", 1, 60, blend) ||
      !read_count(*parsed, "--beam", 1, 4096, beam) ||
      !read_count(*parsed, "--threads", 1, 1024, threads)) {
    return 2;
  }
  PolicyOptions policy;
  if (auto p = parsed->get("--policy")) {
    Result<PolicyKind> kind = parse_policy(*p);
    if (!kind) return usage_error(kind.error().message);
    policy.kind = *kind;
  }
  policy.beam_width = static_cast<int>(beam);
  const auto example_path = parsed->get("--example");
  const auto example_labels = parsed->get("--example-labels");
  if (policy.kind == PolicyKind::example && !example_path) {
    return usage_error("--policy example needs --example FILE.bvh");
  }
  if (example_labels && !example_path) return usage_error("--example-labels needs --example");
  Result<LabelRule> rule = parse_label_spec(*label_spec);
  if (!rule) {
    // A bad pattern is a usage error; an unreadable or malformed file is an error.
    return label_spec->rfind("regex:", 0) == 0 ? usage_error(rule.error().message)
                                               : error(rule.error().message);
  }
  std::optional<LabelDistances> table;
  if (auto d = parsed->get("--distances")) {
    Result<LabelDistances> t = read_label_distances(*d);
    if (!t) return error(t.error().message);
    table = std::move(*t);
  }
  if (threads > 0) configure_shared_thread_pool(static_cast<int>(threads));

  OpenLibraryOptions open;
  open.load_motions = true;  // the smoothness figure reads the canonical joints
  std::optional<AnalysedLibrary> lib = open_library_reporting(parsed->positional[0], open);
  if (!lib) return 1;
  const CachedAnalysis& a = lib->analysis;

  std::vector<std::string> paths;
  for (const LibraryClip& c : a.clips) paths.push_back(c.path);
  Result<ClipLabels> labels = label_clips(*rule, paths);
  if (!labels) return error(labels.error().message);
  if (labels->names.empty()) {
    return error("labels: '" + *label_spec + "' gives no clip of " + lib->path + " a label");
  }
  if (!table) table = unit_label_distances(labels->names);
  Result<LabelCosts> made_costs = make_label_costs(*labels, *table, a.clips.size());
  if (!made_costs) return error(made_costs.error().message);
  const LabelCosts costs = std::move(*made_costs);

  // The guide of the guided policies, and the example with its expected labels over time
  // (a schedule label@frame,…, or one label for the whole example from --example-labels SPEC or,
  // by default, from the --labels rule applied to the example's file name).
  std::optional<CanonicalMotion> example;
  std::optional<LabelSchedule> schedule;
  if (example_path) {
    LoadOptions load = recipe_options(a.recipe).load;
    load.fps = 30.0;
    Result<LoadedClip> clip = load_clip(*example_path, load);
    if (!clip) return error(clip.error().message);
    example = canonical_motion(clip->clip, clip->map);
    if (example_labels && example_labels->find('@') != std::string::npos) {
      Result<LabelSchedule> s = parse_label_schedule(*example_labels, labels->names);
      if (!s) return usage_error(s.error().message);
      schedule = std::move(*s);
    } else {
      Result<LabelRule> example_rule =
          example_labels ? parse_label_spec(*example_labels) : Result<LabelRule>(*rule);
      if (!example_rule) return error(example_rule.error().message);
      Result<ClipLabels> el = label_clips(*example_rule, {*example_path});
      if (!el) return error(el.error().message);
      if (el->names.empty()) {
        return error(*example_path +
                     ": the label rule gives the example no label (use --example-labels "
                     "label@frame,...)");
      }
      Result<LabelSchedule> s = parse_label_schedule(el->names[0], labels->names);
      if (!s) return error(*example_path + ": " + s.error().message);
      schedule = std::move(*s);
    }
  }
  // Every policy gets the guide: the guided ones follow it, and every dance's style drift is
  // measured with it.
  Result<StyleGuide> made_guide = make_style_guide(*lib, example ? &*example : nullptr);
  if (!made_guide) {
    return error((example_path ? *example_path : lib->path) + ": " + made_guide.error().message);
  }
  const StyleGuide guide = std::move(*made_guide);
  policy.guide = &guide;

  // The three graphs at the same thresholds and weights, the runs and their scores.
  EvaluationInput input;
  input.candidates = &a.candidates;
  input.frame_counts = lib->frame_counts;
  input.canonical = lib->canonical;
  input.guide = &guide;
  input.costs = &costs;
  input.params = params;
  input.policy = policy;
  input.runs = runs;
  input.transitions = transitions;
  input.seed = seed;
  input.blend = static_cast<int>(blend);
  input.example = example ? &*example : nullptr;
  input.schedule = schedule ? &*schedule : nullptr;
  input.library_name = lib->path;
  input.example_name = example_path ? *example_path : std::string();
  Result<Evaluation> evaluated = run_evaluation(input);
  if (!evaluated) return error(evaluated.error().message);
  const Evaluation& ev = *evaluated;
  const int method_count = ev.method_count;
  const std::array<MethodEvaluation, 3>& methods = ev.methods;
  const std::vector<StartFrame>& starts = ev.starts;
  const std::vector<double>& clip_changes = ev.clip_changes;
  const std::vector<double>& clip_window_maxima = ev.clip_window_maxima;
  const int64_t example_transitions = ev.example_transitions;
  const double chance = same_label_chance(costs);
  const double reduction =
      edge_reduction(methods[0].graph.stats.passing, methods[1].graph.stats.passing);
  const double reduction_kept = edge_reduction(methods[0].graph.stats.transitions_kept,
                                               methods[1].graph.stats.transitions_kept);
  const double reduction27 = method_count > 2 ? edge_reduction(methods[0].graph.stats.passing,
                                                               methods[2].graph.stats.passing)
                                              : 0.0;
  const double stretch_reduction =
      edge_reduction(methods[0].stretch_edges, methods[1].stretch_edges);
  const double clip_p95 = quantile(clip_changes, 0.95);
  const std::vector<std::string> unused = unused_table_labels(*table, labels->names);
  // Mean and sample standard deviation of each method's divergence over the runs.
  double divergence_mean[kMethodCount] = {}, divergence_sd[kMethodCount] = {};
  for (int m = 0; m < method_count && example; ++m) {
    std::tie(divergence_mean[m], divergence_sd[m]) = mean_and_sd(methods[m].divergence);
  }

  if (parsed->has("--json")) {
    nlohmann::ordered_json counts = nlohmann::ordered_json::object();
    for (size_t l = 0; l < labels->names.size(); ++l) {
      counts[labels->names[l]] = labels->label_clip_count[l];
    }
    nlohmann::ordered_json j = {
        {"library", lib->path},
        {"clips", a.clips.size()},
        {"params", graph_params_json(params)},
        {"policy", policy_name(policy.kind)},
        {"runs", runs},
        {"transitions", transitions},
        {"seed", seed},
        {"blend", blend},
        {"labels",
         {{"count", labels->names.size()},
          {"clips", counts},
          {"unlabelled", labels->unlabelled},
          {"unmatched_entries", labels->unmatched_entries},
          {"unused_distance_labels", unused},
          {"distances", table->source.empty() ? "0/1" : table->source}}},
        {"chance_same_label_share", chance},
        {"mg", method_json(methods[0], *labels)},
        {"lmamg", method_json(methods[1], *labels)},
        {"lmamg27", method_count > 2 ? method_json(methods[2], *labels) : nullptr},
        {"edge_reduction", reduction},
        {"edge_reduction_kept", reduction_kept},
        {"edge_reduction_lmamg27", reduction27},
        {"stretch",
         {{"frames", kStretchFrames},
          {"mg", methods[0].stretch_edges},
          {"lmamg", methods[1].stretch_edges},
          {"lmamg27", method_count > 2 ? nlohmann::ordered_json(methods[2].stretch_edges)
                                       : nlohmann::ordered_json(nullptr)},
          {"reduction", stretch_reduction}}},
        {"smoothness_clip_p95", clip_p95},
        {"smoothness_clip_window_p95", quantile(clip_window_maxima, 0.95)},
        {"starts", nlohmann::ordered_json::array()},
    };
    for (const StartFrame& s : starts) {
      j["starts"].push_back({{"clip", a.clips[s.clip].name}, {"frame", s.frame}});
    }
    if (example) {
      nlohmann::ordered_json sched = nlohmann::ordered_json::array();
      for (size_t i = 0; i < schedule->label.size(); ++i) {
        sched.push_back({{"label", labels->names[schedule->label[i]]},
                         {"from_frame", schedule->start_frame[i]}});
      }
      nlohmann::ordered_json d = {{"example", *example_path},
                                  {"frames", example->frame_count},
                                  {"transitions", example_transitions},
                                  {"schedule", sched}};
      for (int m = 0; m < method_count; ++m) {
        d[graph_method_name(kMethods[m])] = {{"divergence", divergence_mean[m]},
                                             {"sd", divergence_sd[m]},
                                             {"runs", methods[m].divergence},
                                             {"scored", methods[m].divergence_scored}};
      }
      j["divergence"] = d;
    }
    std::printf("%s\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    return 0;
  }

  std::printf("%s: %zu clips, %zu labels (%zu unlabelled clips), distances %s\n", lib->path.c_str(),
              a.clips.size(), labels->names.size(), labels->unlabelled.size(),
              table->source.empty() ? "0/1" : table->source.c_str());
  std::printf(
      "T_MG %.3g, T_LMA %.3g, weights %.3g,%.3g,%.3g,%.3g; policy %s, %lld runs x %lld "
      "transitions, seed %lld\n\n",
      params.t_mg, params.t_lma, params.weights.w[0], params.weights.w[1], params.weights.w[2],
      params.weights.w[3], policy_name(policy.kind), static_cast<long long>(runs),
      static_cast<long long>(transitions), static_cast<long long>(seed));
  std::printf("%-8s %8s %8s %8s %8s %10s %10s %8s %8s %8s\n", "method", "cost", "cost_sd", "same",
              "edge_same", "edges", "cross", "jump_p50", "jump_p95", "drift");
  for (int m = 0; m < method_count; ++m) {
    const MethodEvaluation& r = methods[m];
    std::printf("%-8s %8.4f %8.4f %8.3f %8.3f %10lld %10lld %8.3f %8.3f %8.4f\n",
                graph_method_name(kMethods[m]), r.summary.cost, r.summary.cost_sd,
                r.summary.same_label_share, r.edges.same_label_share(),
                static_cast<long long>(r.graph.stats.transitions_kept),
                static_cast<long long>(r.edges.cross_clip_edges), r.smoothness.median,
                r.smoothness.p95, mean_and_sd(r.drift).first);
  }
  std::printf(
      "\nchance same-label share %.3f; edge reduction MG -> LMA MG %.1f %% (kept edges "
      "%.1f %%, LMA MG* %.1f %%)\n",
      chance, 100 * reduction, 100 * reduction_kept, 100 * reduction27);
  std::printf(
      "first %lld frames of MG run 0: %lld MG / %lld LMA MG candidate transitions "
      "(%.1f %% fewer)\n",
      static_cast<long long>(kStretchFrames), static_cast<long long>(methods[0].stretch_edges),
      static_cast<long long>(methods[1].stretch_edges), 100 * stretch_reduction);
  std::printf(
      "velocity change inside clips, 95th percentile: %.3f m/s per frame, %.3f m/s over "
      "%lld-frame stretches (cuts above it: MG %.1f %%, LMA MG %.1f %%, LMA MG* %.1f %%)\n",
      clip_p95, quantile(clip_window_maxima, 0.95), static_cast<long long>(blend + 2),
      100 * methods[0].smoothness.share_above_clip_window_p95,
      100 * methods[1].smoothness.share_above_clip_window_p95,
      100 * methods[2].smoothness.share_above_clip_window_p95);
  if (example) {
    std::printf(
        "by-example divergence (%s, %lld transitions): MG %.4f, LMA MG %.4f, LMA MG* "
        "%.4f\n",
        example_path->c_str(), static_cast<long long>(example_transitions), divergence_mean[0],
        divergence_mean[1], divergence_mean[2]);
  }
  if (!labels->unmatched_entries.empty()) {
    std::printf("label rows matching no clip: %zu\n", labels->unmatched_entries.size());
  }
  if (!unused.empty()) std::printf("distance labels matching no clip: %zu\n", unused.size());
  if (method_count < kMethodCount) {
    std::printf("LMA MG* left out: it drops SPACE, the only weighted component\n");
  }
  return 0;
}

}  // namespace ks::cli
