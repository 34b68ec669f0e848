// kinesphere-cli eval: the paper's evaluation (LMA_SPEC §10) of MG, LMA MG and LMA MG* on an
// analysed library, with style labels from file names or a CSV.
//
// Every run r (0 … R − 1) of every method uses seed + r for the policy and starts from the same
// frame, drawn with seed + r among the frames of all three graphs where the policy's segments may
// start (its minimum segment length), so the methods are compared from the same start. Runs are
// independent items on the shared pool, each writing its own slot, so the figures do not depend on
// the thread count.

#include "app/cli/eval_command.h"

#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/compose_flags.h"
#include "app/cli/eval_plan.h"
#include "app/cli/graph_options.h"
#include "app/cli/synth_plan.h"
#include "core/eval/beat_alignment.h"
#include "core/eval/metrics.h"
#include "core/jobs/thread_pool.h"
#include "core/synthesis/transition_blend.h"
#include "core/workflow/dance_duration.h"

namespace ks::cli {

namespace {

constexpr const char* kEvalName = "eval";

// The run counts, blend window, beam width and threads.
Status read_counts(const ParsedArgs& parsed, EvalOptions& o) {
  int64_t beam = o.policy.beam_width;
  for (const Status& s : {read_whole_number(parsed, "--runs", 1, 1000, o.runs),
                          read_whole_number(parsed, "--transitions", 1, 1e6, o.transitions),
                          read_whole_number(parsed, "--seed", 0, 9007199254740992.0, o.seed),
                          read_whole_number(parsed, "--blend", 1, 60, o.blend),
                          read_whole_number(parsed, "--beam", 1, 4096, beam),
                          read_whole_number(parsed, "--threads", 1, 1024, o.threads)}) {
    if (!s) return s;
  }
  o.policy.beam_width = static_cast<int>(beam);
  return Ok{};
}

// The policy, the example and its labels.
Status read_policy(const ParsedArgs& parsed, EvalOptions& o) {
  if (auto p = parsed.get("--policy")) {
    Result<PolicyKind> kind = parse_policy(*p);
    if (!kind) return kind.error();
    o.policy.kind = *kind;
  }
  if (auto p = parsed.get("--protocol")) {
    Result<EvaluationProtocol> protocol = parse_protocol(*p);
    if (!protocol) return Error{"--protocol: " + protocol.error().message};
    o.protocol = *protocol;
  }
  if (Status s = read_min_segment(parsed, o.policy.min_segment); !s) return s;
  if (Status s = read_novelty_memory(parsed, o.policy.novelty_memory); !s) return s;
  o.example.example_path = parsed.get("--example");
  o.example.example_labels = parsed.get("--example-labels");
  if (o.example.example_labels && !o.example.example_path) {
    return Error{"--example-labels needs --example"};
  }
  // A bad pattern is a usage error; an unreadable or malformed label file is an error (run).
  if (o.labels.label_spec.rfind("regex:", 0) == 0) {
    if (Result<LabelRule> rule = parse_label_spec(o.labels.label_spec); !rule) return rule.error();
  }
  return Ok{};
}

// What the policy (the command line's or the plan's) needs: an example for example, highest or
// random for a novelty memory.
Status check_policy(const EvalOptions& o) {
  if (o.policy.kind == PolicyKind::example && !o.example.example_path) {
    return Error{"--policy example needs --example FILE.bvh"};
  }
  return check_novelty_memory(o.policy);
}

// The figures derived from the evaluation that the printout shows beside it.
void derive_figures(const EvalOptions& o, const EvaluationSetup& setup, EvalReport& r) {
  const Evaluation& ev = r.evaluation;
  const LabelDistances& table = setup.distances;
  r.figures = evaluation_figures(ev, setup.labels, setup.costs, table, static_cast<int>(o.runs),
                                 static_cast<int>(o.transitions));
  r.stretch_reduction = edge_reduction(ev.methods[0].stretch_edges, ev.methods[1].stretch_edges);
  r.clip_p95 = quantile(ev.clip_changes, 0.95);
  r.clip_window_p95 = quantile(ev.clip_window_maxima, 0.95);
  for (int m = 0; m < ev.method_count && setup.example; ++m) {
    r.divergence[m] = mean_and_sd(ev.methods[m].divergence);
  }
}

// One line per method: cost, same-label shares, edges, jumps at the cuts and drift; then one
// with how much the dances repeat themselves.
void print_method_table(const Evaluation& ev) {
  std::printf("%-8s %8s %8s %8s %8s %10s %10s %8s %8s %8s\n", "method", "cost", "cost_sd", "same",
              "edge_same", "edges", "cross", "jump_p50", "jump_p95", "drift");
  for (int m = 0; m < ev.method_count; ++m) {
    const MethodEvaluation& e = ev.methods[m];
    std::printf("%-8s %8.4f %8.4f %8.3f %8.3f %10lld %10lld %8.3f %8.3f %8.4f\n",
                graph_method_name(kEvaluationMethods[m]), e.summary.cost, e.summary.cost_sd,
                e.summary.same_label_share, e.edges.same_label_share(),
                static_cast<long long>(e.graph.stats.transitions_kept),
                static_cast<long long>(e.edges.cross_clip_edges), e.smoothness.median,
                e.smoothness.p95, mean_and_sd(e.drift).first);
  }
  std::printf("\n%-8s %9s %9s %13s %10s %11s\n", "method", "distinct", "repeat", "longest_rep_s",
              "short_seg", "clips");
  for (int m = 0; m < ev.method_count; ++m) {
    const RunSummary& s = ev.methods[m].summary;
    std::printf("%-8s %9.3f %9.3f %13.1f %10.3f %11.1f\n", graph_method_name(kEvaluationMethods[m]),
                s.distinct_transition_share, s.repeat_share, s.longest_repeat_s,
                s.short_segment_share, s.distinct_clips);
  }
}

}  // namespace

Outcome<EvalOptions> parse_eval_options(const Args& args) {
  std::set<std::string> valued = graph_option_names(false);
  valued.insert({"--labels", "--distances", "--runs", "--transitions", "--seed", "--policy",
                 "--blend", "--beam", "--threads", "--example", "--example-labels", "--protocol",
                 "--min-segment", "--plan", "--novelty-memory"});
  std::set<std::string> flags = {"--json"};
  add_compose_names(flags, valued);
  add_music_names(valued);
  Result<ParsedArgs> parsed = read_args(args, flags, valued);
  if (!parsed) return usage_failure(kEvalName, parsed.error().message);
  const auto label_spec = parsed->get("--labels");
  if (parsed->positional.size() != 1 || !label_spec) return usage_line_failure(kEvalName);
  EvalOptions o;
  o.library = parsed->positional[0];
  o.labels.label_spec = *label_spec;
  o.labels.distances_path = parsed->get("--distances").value_or("");
  o.blend = BlendOptions{}.window;
  o.json = parsed->has("--json");
  for (Status s : {read_graph_options(*parsed, o.params), read_counts(*parsed, o)}) {
    if (!s) return usage_failure(kEvalName, s.error().message);
  }
  if (Status s = read_policy(*parsed, o); !s) return usage_failure(kEvalName, s.error().message);
  if (Status s = read_compose_flags(*parsed, o.policy.compose); !s) {
    return usage_failure(kEvalName, s.error().message);
  }
  // The plan's settings, where the command line gives none, come before the policy's checks.
  if (auto plan = parsed->get("--plan")) {
    if (Status s = read_eval_plan(*plan, *parsed, o); !s) return file_failure(s.error().message);
  }
  if (Status s = check_policy(o); !s) return usage_failure(kEvalName, s.error().message);
  Result<std::optional<MusicRequest>> music = read_music_request(*parsed);
  if (!music) return usage_failure(kEvalName, music.error().message);
  o.music = std::move(*music);
  if (o.music && parsed->get("--policy") && o.policy.kind != PolicyKind::compose) {
    return usage_failure(kEvalName, "--music composes with --policy compose");
  }
  if (o.music && o.plan) return usage_failure(kEvalName, "give --music or --plan, not both");
  return o;
}

Outcome<EvalReport> run_eval(const EvalOptions& o) {
  Result<LabelSources> sources = read_label_sources(o.labels);
  if (!sources) return command_failure(kEvalName, sources.error().message);
  if (o.threads > 0) configure_shared_thread_pool(static_cast<int>(o.threads));
  OpenLibraryOptions open;
  open.load_motions = true;  // the smoothness figure reads the canonical joints
  Outcome<AnalysedLibrary> opened = open_library_step(o.library, open);
  if (const Failure* f = std::get_if<Failure>(&opened)) return *f;
  const AnalysedLibrary& lib = std::get<AnalysedLibrary>(opened);
  const LibraryView view = library_view(lib);

  EvaluationSetupStep step = EvaluationSetupStep::none;
  Result<EvaluationSetup> setup = make_evaluation_setup(*sources, view, o.example, &step);
  if (!setup) {
    // A written schedule naming labels the library lacks is a usage error.
    return step == EvaluationSetupStep::schedule
               ? usage_failure(kEvalName, setup.error().message)
               : command_failure(kEvalName, setup.error().message);
  }
  // The three graphs at the same thresholds and weights, the runs and their scores.
  EvaluationInput input = setup->input(view);
  input.params = o.params;
  input.policy = o.policy;
  input.protocol = o.protocol;
  input.runs = o.runs;
  input.transitions = o.transitions;
  input.seed = o.seed;
  input.blend = static_cast<int>(o.blend);
  ComposePlan plan;  // read by the runs through input.policy, so it lives as long
  if (o.plan) {
    if (Status s = apply_plan(*o.plan, view, plan, input.policy); !s) {
      return file_failure(s.error().message);
    }
    input.start_source = plan_name(*o.plan) + ": /start";
    if (o.seconds) input.frames = dance_frames(*o.seconds);
  }
  Result<Evaluation> evaluated = run_evaluation(input);
  if (!evaluated) return command_failure(kEvalName, evaluated.error().message);

  EvalReport r;
  r.library = lib.path;
  for (const LibraryClip& c : lib.analysis.clips) r.clip_names.push_back(c.name);
  r.evaluation = std::move(*evaluated);
  derive_figures(o, *setup, r);
  Result<StyleRank> rank = style_rank(setup->guide, guide_weights(o.params), setup->labels);
  if (!rank) return command_failure(kEvalName, rank.error().message);
  r.style_rank = *rank;
  rank =
      style_rank(setup->guide, guide_weights(o.params), setup->labels, StyleTargetSpace::residual);
  if (!rank) return command_failure(kEvalName, rank.error().message);
  r.style_rank_residual = *rank;
  r.labels = setup->labels;
  r.schedule = setup->schedule;
  r.example_frames = setup->example ? setup->example->frame_count : 0;
  if (o.plan) describe_plan(plan, r.labels, r);
  if (o.music) {
    PolicyOptions policy = o.policy;
    policy.kind = PolicyKind::compose;
    policy.guide = &setup->guide;
    Result<EvalMusic> music = evaluate_music(*o.music, r.evaluation, lib, o.params, policy, o.runs,
                                             o.seed, BlendOptions{static_cast<int>(o.blend)});
    if (!music) return file_failure(music.error().message);
    r.music = std::move(*music);
  }
  return r;
}

void print_eval(const EvalOptions& o, const EvalReport& r) {
  if (o.json) {
    std::printf("%s\n", eval_json(o, r).c_str());
    return;
  }
  const auto& methods = r.evaluation.methods;
  const EvaluationFigures& f = r.figures;
  const GraphParams& p = o.params;
  std::printf("%s: %zu clips, %zu labels (%zu unlabelled clips), distances %s\n", r.library.c_str(),
              r.clip_names.size(), r.labels.names.size(), r.labels.unlabelled.size(),
              f.distances.c_str());
  char length[48];
  if (o.seconds) {
    std::snprintf(length, sizeof length, "%g s", *o.seconds);
  } else {
    std::snprintf(length, sizeof length, "%lld transitions", static_cast<long long>(o.transitions));
  }
  std::printf(
      "T_MG %.3g, T_LMA %.3g, weights %.3g,%.3g,%.3g,%.3g; policy %s, protocol %s, segments of "
      "%d frames or more, %lld runs x %s, seed %lld\n\n",
      p.t_mg, p.t_lma, p.weights.w[0], p.weights.w[1], p.weights.w[2], p.weights.w[3],
      policy_name(o.policy.kind), protocol_name(o.protocol), o.policy.min_segment,
      static_cast<long long>(o.runs), length, static_cast<long long>(o.seed));
  print_method_table(r.evaluation);
  print_plan_lines(o, r);
  std::printf(
      "\nchance same-label share %.3f; edge reduction MG -> LMA MG %.1f %% (kept edges "
      "%.1f %%, LMA MG* %.1f %%)\n",
      f.chance, 100 * f.edge_reduction, 100 * f.edge_reduction_kept,
      100 * f.edge_reduction_lmamg27);
  std::printf(
      "style rank: S to a clip's mean style puts the windows of its label at percentile %.0f "
      "(50 is chance; %lld clips), %.0f movement-normalised\n",
      100 * r.style_rank.same_label, static_cast<long long>(r.style_rank.clips),
      100 * r.style_rank_residual.same_label);
  std::printf(
      "first %lld frames of MG run 0: %lld MG / %lld LMA MG candidate transitions "
      "(%.1f %% fewer)\n",
      static_cast<long long>(kEvaluationStretchFrames),
      static_cast<long long>(methods[0].stretch_edges),
      static_cast<long long>(methods[1].stretch_edges), 100 * r.stretch_reduction);
  std::printf(
      "velocity change inside clips, 95th percentile: %.3f m/s per frame, %.3f m/s over "
      "%lld-frame stretches (cuts above it: MG %.1f %%, LMA MG %.1f %%, LMA MG* %.1f %%)\n",
      r.clip_p95, r.clip_window_p95, static_cast<long long>(o.blend + 2),
      100 * methods[0].smoothness.share_above_clip_window_p95,
      100 * methods[1].smoothness.share_above_clip_window_p95,
      100 * methods[2].smoothness.share_above_clip_window_p95);
  if (r.schedule) {
    std::printf(
        "by-example divergence (%s, %lld transitions): MG %.4f, LMA MG %.4f, LMA MG* "
        "%.4f\n",
        o.example.example_path->c_str(), static_cast<long long>(r.evaluation.example_transitions),
        r.divergence[0].first, r.divergence[1].first, r.divergence[2].first);
  }
  if (!f.unmatched_entries.empty()) {
    std::printf("label rows matching no clip: %zu\n", f.unmatched_entries.size());
  }
  if (!f.unused_distance_labels.empty()) {
    std::printf("distance labels matching no clip: %zu\n", f.unused_distance_labels.size());
  }
  if (r.music) {
    const MusicTiming& t = r.music->timing;
    std::printf(
        "music %s: %.2f BPM, %zu beats, %.2f s; BAS (sigma %.2f s, 30 fps) of the "
        "library's clips %.3f\n",
        o.music->track.c_str(), t.beats.grid.bpm, t.section_beats.size(), t.seconds(),
        kBeatAlignSigma, r.music->bas_library);
    for (int m = 0; m < r.evaluation.method_count; ++m) {
      const MusicMethodFigures& f = r.music->methods[static_cast<size_t>(m)];
      std::printf("  %-8s BAS %.3f (unwarped %.3f), cuts on a beat %.1f %%\n",
                  graph_method_name(kEvaluationMethods[m]), f.bas, f.bas_unwarped,
                  100 * f.cuts_on_beat_share);
    }
  }
  if (r.evaluation.method_count < static_cast<int>(kEvaluationMethods.size())) {
    std::printf("LMA MG* left out: it drops SPACE, the only weighted component\n");
  }
}

int eval_command(const Args& args) {
  return run_steps(args, parse_eval_options, run_eval, print_eval);
}

}  // namespace ks::cli
