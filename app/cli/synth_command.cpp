// kinesphere-cli synth: walks the graph of a .ksa with a policy into a dance and writes it as
// JSON (segments and transitions), or baked and blended as glTF 2.0 binary or BVH on the
// library's skeleton; --project also stores the dance in a project file (see export); --plan
// reads a plan file (synth_plan.h).

#include "app/cli/synth_command.h"

#include <charconv>
#include <cstdio>
#include <filesystem>

#include "app/cli/args.h"
#include "app/cli/bvh_units_option.h"
#include "app/cli/compose_flags.h"
#include "app/cli/graph_options.h"
#include "app/cli/reporting.h"
#include "app/cli/synth_plan.h"
#include "core/base/atomic_file.h"
#include "core/io/project_file.h"
#include "core/motion/clip.h"
#include "core/synthesis/skeleton_groups.h"
#include "core/workflow/example_motion.h"
#include "core/workflow/library_view.h"

namespace ks::cli {

namespace {

constexpr const char* kSynthName = "synth";

// Parses a whole non-negative integer that fits T; false on any other text.
template <class T>
bool parse_whole(const std::string& text, T& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty() && text[0] != '-';
}

// The output file and the options only some formats take.
Status read_output(const ParsedArgs& parsed, SynthOptions& o) {
  o.output = parsed.get("-o");
  o.project = parsed.get("--project");
  if (o.output) o.format = output_format(*o.output);
  if (o.output && o.format == OutputFormat::unknown) {
    return Error{*o.output + ": the output must end in .json, .glb or .bvh"};
  }
  o.mesh = !parsed.has("--no-mesh");
  if (!o.mesh && (!o.output || o.format != OutputFormat::glb)) {
    return Error{"--no-mesh is for .glb"};
  }
  return read_bvh_units(parsed, o.output && o.format == OutputFormat::bvh, o.units_per_metre);
}

// The policy, its seed and the dance's length.
Status read_dance(const ParsedArgs& parsed, DanceDurationOptions& d) {
  d.policy.kind = PolicyKind::compose;  // the default of synth
  if (auto name = parsed.get("--policy")) {
    Result<PolicyKind> kind = parse_policy(*name);
    if (!kind) return Error{"--policy: " + kind.error().message};
    d.policy.kind = *kind;
  }
  if (auto s = parsed.get("--seed"); s && !parse_whole(*s, d.policy.seed)) {
    return Error{"--seed expects a non-negative integer, got '" + *s + "'"};
  }
  if (parsed.get("--transitions") && parsed.get("--seconds")) {
    return Error{"give --transitions or --seconds, not both"};
  }
  if (auto t = parsed.get("--transitions");
      t && (!parse_whole(*t, d.transitions) || d.transitions > kMaxDanceTransitions)) {
    return Error{"--transitions expects an integer 0 to " + std::to_string(kMaxDanceTransitions) +
                 ", got '" + *t + "'"};
  }
  // --seconds: a frame budget at 30 fps; the dance is composed long enough, then cut to it.
  if (auto s = parsed.get("--seconds")) {
    Result<double> seconds = read_number("--seconds", *s);
    if (!seconds) return seconds.error();
    if (!(*seconds > 0) || *seconds > kMaxDanceSeconds) {
      return Error{"--seconds must be positive (at most a day)"};
    }
    d.seconds = *seconds;
  }
  return Ok{};
}

// The blend window, units, name, minimum segment, look-ahead and beam width.
Status read_details(const ParsedArgs& parsed, SynthOptions& o) {
  if (auto b = parsed.get("--blend")) {
    if (!parse_whole(*b, o.blend.window) || !validate_blend_options(o.blend).ok()) {
      return Error{"--blend expects frames 1 to 60, got '" + *b + "'"};
    }
  }
  if (Status s = read_min_segment(parsed, o.dance.policy.min_segment); !s) return s;
  if (Status s = read_novelty_memory(parsed, o.dance.policy.novelty_memory); !s) return s;
  o.name = parsed.get("--name").value_or("dance");
  if (o.name.empty()) return Error{"--name must not be empty"};
  PolicyOptions& policy = o.dance.policy;
  for (auto [option, value] :
       {std::pair{"--lookahead", &policy.lookahead}, std::pair{"--beam", &policy.beam_width}}) {
    auto text = parsed.get(option);
    if (text && !(parse_whole(*text, *value) && *value >= 1 && *value <= 100000)) {
      return Error{std::string(option) + " expects an integer 1 to 100000, got '" + *text + "'"};
    }
  }
  return Ok{};
}

// Whether the policy follows an example clip when one is given.
bool follows_example(const PolicyOptions& policy) {
  return policy.kind == PolicyKind::example || policy.kind == PolicyKind::global;
}

// Whether the policy reads a style guide (the library's style vectors and motions).
bool guided(const PolicyOptions& policy) {
  return follows_example(policy) || policy.kind == PolicyKind::compose;
}

// The example (when one is followed) and its check against the policy, which reads the novelty
// memory only when it is highest or random.
Status read_example(const ParsedArgs& parsed, SynthOptions& o) {
  o.example = parsed.get("--example");
  const PolicyOptions& policy = o.dance.policy;
  if (o.example && !follows_example(policy)) {
    return Error{std::string("--example: the ") + policy_name(policy.kind) +
                 " policy follows no example"};
  }
  if (policy.kind == PolicyKind::example && !o.example) {
    return Error{"--policy example needs --example FILE.bvh"};
  }
  return check_novelty_memory(policy);
}

// The guided policies' style guide, with the example read as the analysis read the library.
Outcome<std::optional<StyleGuide>> guide_for(const SynthOptions& o, const AnalysedLibrary& lib) {
  if (!guided(o.dance.policy)) return std::optional<StyleGuide>();
  std::optional<CanonicalMotion> example;
  if (o.example) {
    Result<CanonicalMotion> read = load_example(lib.analysis.recipe, ExampleOptions{*o.example});
    if (!read) return file_failure(read.error().message);
    example = std::move(*read);
  }
  Result<StyleGuide> made =
      make_library_guide(library_view(lib), example ? &*example : nullptr, o.example.value_or(""));
  if (!made) return file_failure(made.error().message);
  return std::optional<StyleGuide>(std::move(*made));
}

// The graph the dance walks; a graph without frames is an error that says what to do.
Outcome<MotionGraph> graph_for(const SynthOptions& o, const AnalysedLibrary& lib) {
  const std::vector<int32_t> groups = skeleton_groups(lib.motions);
  Result<MotionGraph> graph =
      build_motion_graph(lib.analysis.candidates, lib.frame_counts, o.params, groups);
  if (!graph) return file_failure(lib.path + ": " + graph.error().message);
  if (graph->stats.frames_kept == 0) {
    char line[160];
    std::snprintf(line, sizeof(line), "no frame survives T_MG %g, T_LMA %g with %s", o.params.t_mg,
                  o.params.t_lma, graph_method_name(o.params.method));
    return file_failure(lib.path + ": " + line + ": lower the thresholds");
  }
  return std::move(*graph);
}

// Writes the dance to the output file and the project, as asked; a dance on music is written as
// it is played (warped), its JSON with the music block.
Status write_dance(const SynthOptions& o, const AnalysedLibrary& lib, const SynthDescription& d,
                   const MusicTiming* timing, const MusicDance* on_music) {
  if (o.output && o.format == OutputFormat::json) {
    std::string text = synth_json(d);
    if (on_music) {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
      Result<MusicScores> scores = music_scores(*on_music, *timing, lib);
      if (!scores) return Error{lib.path + ": " + scores.error().message};
      j["music"] = music_synth_json(*o.music, *timing, *on_music, *scores);
      text = j.dump(2);
    }
    if (Status s = write_file_atomically(*o.output, text + "\n"); !s) return s;
  } else if (o.output && on_music) {
    if (Status s =
            save_music_dance(*on_music, *timing, *o.output, o.name, o.mesh, o.units_per_metre);
        !s) {
      return s;
    }
  } else if (o.output) {
    BakeOutputOptions out;
    out.blend = o.blend;
    out.mesh = o.mesh;
    out.units_per_metre = o.units_per_metre;
    out.name = o.name;
    if (Status s = bake_and_save(lib, d.composition, *o.output, out); !s) return s;
  }
  if (o.project) return store_in_project(*o.project, lib, d, o.name);
  return Ok{};
}

// A --project that exists must be a valid project (it is updated, never overwritten blindly);
// said before any work. (A path the system refuses, such as a name too long, is not there: the
// save says why; the throwing std::filesystem::exists used to abort the program.)
Status check_project_target(const std::optional<std::string>& project) {
  std::error_code ec;
  if (!project || !std::filesystem::exists(*project, ec)) return Ok{};
  if (Result<Project> p = load_project_reporting(*project); !p) {
    return Error{p.error().message + " (not overwritten)"};
  }
  return Ok{};
}

}  // namespace

Outcome<SynthOptions> parse_synth_options(const Args& args) {
  std::set<std::string> valued = graph_option_names(true);
  valued.insert({"--policy", "--example", "--lookahead", "--beam", "--transitions", "--seconds",
                 "--seed", "--blend", "-o", "--project", "--name", "--plan", "--min-segment",
                 "--novelty-memory"});
  valued.merge(bvh_unit_option_names());
  std::set<std::string> flags = {"--no-mesh"};
  add_compose_names(flags, valued);
  add_music_names(valued);
  Result<ParsedArgs> parsed = read_args(args, flags, valued);
  if (!parsed) return usage_failure(kSynthName, parsed.error().message);
  if (parsed->positional.size() != 1 || (!parsed->get("-o") && !parsed->get("--project"))) {
    return usage_line_failure(kSynthName);
  }
  SynthOptions o;
  o.library = parsed->positional[0];
  for (Status s : {read_output(*parsed, o), read_graph_options(*parsed, o.params),
                   read_dance(*parsed, o.dance), read_details(*parsed, o),
                   read_compose_flags(*parsed, o.dance.policy.compose)}) {
    if (!s) return usage_failure(kSynthName, s.error().message);
  }
  // The plan's settings, where the command line gives none, come before the example's checks.
  if (auto plan = parsed->get("--plan")) {
    if (Status s = read_synth_plan(*plan, *parsed, o); !s) return file_failure(s.error().message);
  }
  if (Status s = read_example(*parsed, o); !s) return usage_failure(kSynthName, s.error().message);
  Result<std::optional<MusicRequest>> music = read_music_request(*parsed);
  if (!music) return usage_failure(kSynthName, music.error().message);
  o.music = std::move(*music);
  if (o.music && (parsed->get("--transitions") || parsed->get("--seconds"))) {
    return usage_failure(kSynthName,
                         "--music: the dance lasts as long as the music (or its "
                         "--music-section); give no --transitions or --seconds");
  }
  if (o.music && o.dance.policy.kind != PolicyKind::compose) {
    return usage_failure(kSynthName, "--music composes with --policy compose");
  }
  return o;
}

Outcome<SynthReport> run_synth(const SynthOptions& o) {
  if (Status target = check_project_target(o.project); !target) {
    return file_failure(target.error().message);
  }
  // The clips are read even for JSON output: their skeletons decide which transitions a baked
  // dance can use (and the guide reads their style vectors).
  Outcome<AnalysedLibrary> opened = open_library_step(o.library, OpenLibraryOptions{});
  if (const Failure* f = std::get_if<Failure>(&opened)) return *f;
  const AnalysedLibrary& lib = std::get<AnalysedLibrary>(opened);
  Outcome<std::optional<StyleGuide>> guide = guide_for(o, lib);
  if (const Failure* f = std::get_if<Failure>(&guide)) return *f;
  Outcome<MotionGraph> graph = graph_for(o, lib);
  if (const Failure* f = std::get_if<Failure>(&graph)) return *f;

  DanceDurationOptions dance = o.dance;
  if (const auto& g = std::get<std::optional<StyleGuide>>(guide)) dance.policy.guide = &*g;
  const MotionGraph& walked = std::get<MotionGraph>(graph);
  ComposePlan plan;  // read by the policy through dance.policy, so it lives as long
  if (o.plan) {
    if (Status s = apply_synth_plan(*o.plan, lib, walked, plan, dance.policy); !s) {
      return file_failure(s.error().message);
    }
  }
  std::optional<MusicTiming> timing;
  std::optional<MusicDance> on_music;
  Result<ComposedDance> composed = ComposedDance{};
  if (o.music) {
    Result<MusicTiming> t = open_music(*o.music);
    if (!t) return file_failure(t.error().message);
    timing = std::move(*t);
    Result<MusicDance> m = compose_to_music(walked, lib, dance.policy, *timing, o.blend);
    if (!m) return file_failure(lib.path + ": " + m.error().message);
    on_music = std::move(*m);
    composed->composition = on_music->composition;
    composed->stats = on_music->stats;
  } else {
    composed = compose_for_duration(walked, lib.analysis.candidates, dance);
  }
  if (!composed) return file_failure(lib.path + ": " + composed.error().message);
  const Composition& c = composed->composition;
  if (Status valid = validate_composition(c, lib.frame_counts); !valid) {
    return file_failure(lib.path + ": internal error: " + valid.error().message);
  }
  const SynthDescription description{lib,
                                     c,
                                     o.params,
                                     dance.policy,
                                     composed->stats,
                                     walked.stats,
                                     o.blend,
                                     o.example.value_or("")};
  if (Status written = write_dance(o, lib, description, timing ? &*timing : nullptr,
                                   on_music ? &*on_music : nullptr);
      !written) {
    return file_failure(written.error().message);
  }
  SynthReport report;
  report.segments = c.segments.size();
  report.transitions = c.transitions.size();
  report.frames = c.frame_count();
  report.long_replays = composed->stats.long_replays;
  report.graph_frames = walked.stats.frames_kept;
  if (on_music) {
    report.music_seconds = on_music->warp.at(on_music->baked.frame_count / 30.0);
    report.music_cuts_off = on_music->stats.cuts_off_music;
    report.music_bpm = timing->beats.grid.bpm;
  }
  for (const TargetReach& t : composed->stats.targets) {
    if (!t.on_time()) report.late_targets.push_back(t.name);
  }
  for (size_t k = 0; k < composed->stats.must_starts.size(); ++k) {
    report.musts.emplace_back(plan.must[k].name, composed->stats.must_starts[k]);
  }
  return report;
}

void print_synth(const SynthOptions& o, const SynthReport& r) {
  const PolicyOptions& policy = o.dance.policy;
  std::printf("%s: %zu segments, %zu transitions, %lld frames (%.2f s), %s, %s, seed %llu\n",
              o.output ? o.output->c_str() : o.project->c_str(), r.segments, r.transitions,
              static_cast<long long>(r.frames), play_seconds(r.frames, 30.0),
              graph_method_name(o.params.method), policy_name(policy.kind),
              static_cast<unsigned long long>(policy.seed));
  if (o.music) {
    std::printf("on %s: %.2f BPM, %.2f s played, %lld of %zu cuts off the %s\n",
                o.music->track.c_str(), r.music_bpm, r.music_seconds,
                static_cast<long long>(r.music_cuts_off), r.transitions,
                o.music->options.cut_on == CutOn::bars ? "bars" : "beats");
  }
  for (const auto& [name, frame] : r.musts) {
    std::printf("must %s plays from %.2f s\n", name.c_str(), play_seconds(frame, 30.0));
  }
  // A small library cannot hold a long dance without replays: say so, and why.
  if (r.long_replays == 0 && r.graph_frames < r.frames) {
    std::printf(
        "note: the library is small for this dance: the graph keeps %.1f s of motion for a "
        "%.1f s dance, so some of it plays twice (a larger library, or analyze --mirror, "
        "gives more)\n",
        play_seconds(r.graph_frames, 30.0), play_seconds(r.frames, 30.0));
  }
  if (r.long_replays > 0) {
    std::printf(
        "note: %lld cuts replay a span of more than %.0f s played within %.0f s: the graph keeps "
        "only %.1f s of motion for a %.1f s dance\n",
        static_cast<long long>(r.long_replays), policy.compose.long_replay_seconds,
        policy.compose.long_replay_window_seconds, play_seconds(r.graph_frames, 30.0),
        play_seconds(r.frames, 30.0));
  }
  for (const std::string& name : r.late_targets) {
    std::printf("note: the style target %s was not reached within the first quarter of its time\n",
                name.c_str());
  }
}

int synth_command(const Args& args) {
  return run_steps(args, parse_synth_options, run_synth, print_synth);
}

}  // namespace ks::cli
