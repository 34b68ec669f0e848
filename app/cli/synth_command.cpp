// kinesphere-cli synth: walks the graph of a .ksa with a policy into a dance and writes it as
// JSON (segments and transitions), or baked and blended as glTF 2.0 binary or BVH on the
// library's skeleton; --project also stores the dance in a project file (see export).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/cli/args.h"
#include "app/cli/composition_output.h"
#include "app/cli/graph_options.h"
#include "app/cli/reporting.h"
#include "core/graph/motion_graph.h"
#include "core/io/project_file.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/canonical_motion.h"
#include "core/motion/clip_loader.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/skeleton_groups.h"
#include "core/synthesis/style_guide.h"
#include "core/synthesis/transition_blend.h"

namespace ks::cli {

namespace {

constexpr const char* kUsage =
    "kinesphere-cli synth: usage: synth LIB.ksa [--method mg|lmamg|lmamg27] [--policy NAME] "
    "[--example FILE.bvh] [--lookahead N] [--beam N] [--transitions N | --seconds S] [--seed S] "
    "[--tmg X] [--tlma X] "
    "[--weights b,e,s,p] [--blend K] [-o OUT.json|OUT.bvh|OUT.glb] [--no-mesh] "
    "[--units-per-metre U] [--project PROJECT.json] [--name NAME]\n";

// Parses a whole non-negative integer that fits T; false on any other text.
template <class T>
bool parse_whole(const std::string& text, T& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty() && text[0] != '-';
}

// Keeps the first `frames` frames of a dance (≥ 1): later segments and their cuts are dropped
// and the last one kept is shortened.
void truncate_dance(Composition& c, int64_t frames) {
  int64_t played = 0;
  for (size_t k = 0; k < c.segments.size(); ++k) {
    CompositionSegment& s = c.segments[k];
    if (played + s.length() >= frames) {
      s.last = static_cast<int32_t>(s.first + (frames - played) - 1);
      c.segments.resize(k + 1);
      c.transitions.resize(k);
      return;
    }
    played += s.length();
  }
}

}  // namespace

int synth_command(const Args& args) {
  std::set<std::string> valued = graph_option_names(true);
  valued.insert({"--policy", "--example", "--lookahead", "--beam", "--transitions", "--seconds",
                 "--seed", "--blend", "-o", "--units-per-metre", "--project", "--name"});
  auto parsed = parse_args("synth", args, {"--no-mesh"}, valued);
  if (!parsed) return 2;
  const auto output = parsed->get("-o");
  const auto project_path = parsed->get("--project");
  if (parsed->positional.size() != 1 || (!output && !project_path)) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const OutputFormat format = output ? output_format(*output) : OutputFormat::json;
  if (output && format == OutputFormat::unknown) {
    std::fprintf(stderr, "kinesphere-cli synth: %s: the output must end in .json, .glb or .bvh\n",
                 output->c_str());
    return 2;
  }
  if (parsed->has("--no-mesh") && (!output || format != OutputFormat::glb)) {
    std::fprintf(stderr, "kinesphere-cli synth: --no-mesh is for .glb\n");
    return 2;
  }
  if (parsed->get("--units-per-metre") && (!output || format != OutputFormat::bvh)) {
    std::fprintf(stderr, "kinesphere-cli synth: --units-per-metre is for .bvh\n");
    return 2;
  }

  GraphParams params;
  if (!read_graph_options("synth", *parsed, params)) return 2;
  PolicyOptions policy;
  if (auto name = parsed->get("--policy")) {
    Result<PolicyKind> kind = parse_policy(*name);
    if (!kind) {
      std::fprintf(stderr, "kinesphere-cli synth: --policy: %s\n", kind.error().message.c_str());
      return 2;
    }
    policy.kind = *kind;
  }
  if (auto s = parsed->get("--seed"); s && !parse_whole(*s, policy.seed)) {
    std::fprintf(stderr, "kinesphere-cli synth: --seed expects a non-negative integer, got '%s'\n",
                 s->c_str());
    return 2;
  }
  if (parsed->get("--transitions") && parsed->get("--seconds")) {
    std::fprintf(stderr, "kinesphere-cli synth: give --transitions or --seconds, not both\n");
    return 2;
  }
  int transitions = 10;
  constexpr int kMaxTransitions = 1000000;
  if (auto t = parsed->get("--transitions");
      t && (!parse_whole(*t, transitions) || transitions > kMaxTransitions)) {
    std::fprintf(stderr,
                 "kinesphere-cli synth: --transitions expects an integer 0 to %d, got '%s'\n",
                 kMaxTransitions, t->c_str());
    return 2;
  }
  // --seconds: a frame budget at 30 fps; the dance is composed long enough, then cut to it.
  int64_t budget = 0;
  if (auto s = parsed->get("--seconds")) {
    double seconds = 0;
    if (!parse_number("synth", "--seconds", *s, seconds)) return 2;
    if (!(seconds > 0) || seconds > 24 * 3600) {
      std::fprintf(stderr, "kinesphere-cli synth: --seconds must be positive (at most a day)\n");
      return 2;
    }
    budget = std::max<int64_t>(1, std::llround(seconds * 30.0));
  }
  BlendOptions blend;
  if (auto b = parsed->get("--blend")) {
    if (!parse_whole(*b, blend.window) || !validate_blend_options(blend).ok()) {
      std::fprintf(stderr, "kinesphere-cli synth: --blend expects frames 1 to 60, got '%s'\n",
                   b->c_str());
      return 2;
    }
  }
  double units_per_metre = 1.0;
  if (auto u = parsed->get("--units-per-metre")) {
    if (!parse_number("synth", "--units-per-metre", *u, units_per_metre)) return 2;
    if (!(units_per_metre > 0)) {
      std::fprintf(stderr, "kinesphere-cli synth: --units-per-metre must be positive\n");
      return 2;
    }
  }
  const std::string name = parsed->get("--name").value_or("dance");
  if (name.empty()) {
    std::fprintf(stderr, "kinesphere-cli synth: --name must not be empty\n");
    return 2;
  }
  auto small_count = [&](const std::string& option, int& value) {
    auto text = parsed->get(option);
    if (!text) return true;
    if (parse_whole(*text, value) && value >= 1 && value <= 100000) return true;
    std::fprintf(stderr, "kinesphere-cli synth: %s expects an integer 1 to 100000, got '%s'\n",
                 option.c_str(), text->c_str());
    return false;
  };
  if (!small_count("--lookahead", policy.lookahead) || !small_count("--beam", policy.beam_width))
    return 2;
  const auto example_path = parsed->get("--example");
  const bool guided = policy.kind == PolicyKind::example || policy.kind == PolicyKind::global;
  if (example_path && !guided) {
    std::fprintf(stderr, "kinesphere-cli synth: --example: the %s policy follows no example\n",
                 policy_name(policy.kind));
    return 2;
  }
  if (policy.kind == PolicyKind::example && !example_path) {
    std::fprintf(stderr, "kinesphere-cli synth: --policy example needs --example FILE.bvh\n");
    return 2;
  }

  // A --project that exists must be a valid project (it is updated, never overwritten blindly);
  // said before any work.
  if (project_path && std::filesystem::exists(*project_path)) {
    if (Result<Project> p = load_project(*project_path); !p) {
      std::fprintf(stderr, "%s (not overwritten)\n", p.error().message.c_str());
      return 1;
    }
  }

  // The clips are read even for JSON output: their skeletons decide which transitions a baked
  // dance can use (and the guide reads their style vectors).
  auto library = open_library_reporting(parsed->positional[0], OpenLibraryOptions{});
  if (!library) return 1;
  const CandidateTable& table = library->analysis.candidates;
  const std::vector<int32_t> groups = skeleton_groups(library->motions);

  // The guided policies' style guide, with the example read as the analysis read the library.
  std::optional<StyleGuide> guide;
  if (guided) {
    std::optional<CanonicalMotion> example;
    if (example_path) {
      LoadOptions load = recipe_options(library->analysis.recipe).load;
      load.fps = 30.0;
      Result<LoadedClip> clip = load_clip(*example_path, load);
      if (!clip) {
        std::fprintf(stderr, "%s\n", clip.error().message.c_str());
        return 1;
      }
      example = canonical_motion(clip->clip, clip->map);
    }
    Result<StyleGuide> made = make_style_guide(*library, example ? &*example : nullptr);
    if (!made) {
      std::fprintf(stderr, "%s: %s\n", example_path ? example_path->c_str() : library->path.c_str(),
                   made.error().message.c_str());
      return 1;
    }
    guide = std::move(*made);
    policy.guide = &*guide;
  }

  Result<MotionGraph> graph = build_motion_graph(table, library->frame_counts, params, groups);
  if (!graph) {
    std::fprintf(stderr, "%s: %s\n", library->path.c_str(), graph.error().message.c_str());
    return 1;
  }
  if (graph->stats.frames_kept == 0) {
    std::fprintf(stderr, "%s: no frame survives T_MG %g, T_LMA %g with %s: lower the thresholds\n",
                 library->path.c_str(), params.t_mg, params.t_lma,
                 graph_method_name(params.method));
    return 1;
  }

  PolicyStats stats;
  Result<Composition> dance = Error{""};
  if (budget > 0) {
    // Every segment but the last plays at least one frame, usually min_interval or more.
    int n = static_cast<int>(std::min<int64_t>(budget / policy.min_interval + 2, kMaxTransitions));
    for (;;) {
      stats = {};
      dance = compose(*graph, table, policy, n, &stats);
      if (!dance || dance->frame_count() >= budget || n >= budget || n >= kMaxTransitions) break;
      n = static_cast<int>(std::min<int64_t>({int64_t{2} * n, budget, kMaxTransitions}));
    }
    if (dance) {
      truncate_dance(*dance, budget);
      // The per-transition counters follow the dance that is kept.
      const size_t kept = dance->transitions.size();
      if (stats.example_frames.size() > kept) stats.example_frames.resize(kept);
      if (stats.guide_scores.size() > kept) stats.guide_scores.resize(kept);
    }
  } else {
    dance = compose(*graph, table, policy, transitions, &stats);
  }
  if (!dance) {
    std::fprintf(stderr, "%s: %s\n", library->path.c_str(), dance.error().message.c_str());
    return 1;
  }
  if (Status valid = validate_composition(*dance, library->frame_counts); !valid) {
    std::fprintf(stderr, "%s: internal error: %s\n", library->path.c_str(),
                 valid.error().message.c_str());
    return 1;
  }

  SynthDescription description{*library, *dance,       params, policy,
                               stats,    graph->stats, blend,  example_path.value_or("")};
  if (output) {
    int code = 0;
    if (format == OutputFormat::json) {
      code = save_reporting(*output, synth_json(description).dump(2) + "\n");
    } else {
      BakeOutputOptions out;
      out.blend = blend;
      out.mesh = !parsed->has("--no-mesh");
      out.units_per_metre = units_per_metre;
      out.name = name;
      code = bake_and_save(*library, *dance, *output, out);
    }
    if (code != 0) return code;
  }
  if (project_path) {
    if (int code = store_in_project(*project_path, *library, description, name); code != 0)
      return code;
  }
  std::printf("%s: %zu segments, %zu transitions, %lld frames (%.2f s), %s, %s, seed %llu\n",
              output ? output->c_str() : project_path->c_str(), dance->segments.size(),
              dance->transitions.size(), static_cast<long long>(dance->frame_count()),
              dance->frame_count() / 30.0, graph_method_name(params.method),
              policy_name(policy.kind), static_cast<unsigned long long>(policy.seed));
  return 0;
}

}  // namespace ks::cli
