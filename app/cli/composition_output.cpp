#include "app/cli/composition_output.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/io/clip_export.h"
#include "core/io/project_file.h"

namespace ks::cli {

OutputFormat output_format(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "json"  ? OutputFormat::json
         : ext == "glb" ? OutputFormat::glb
         : ext == "bvh" ? OutputFormat::bvh
                        : OutputFormat::unknown;
}

nlohmann::ordered_json synth_json(const SynthDescription& d) {
  using ordered_json = nlohmann::ordered_json;
  const std::vector<LibraryClip>& clips = d.library.analysis.clips;
  ordered_json segments = ordered_json::array(), transitions = ordered_json::array();
  for (const CompositionSegment& s : d.composition.segments)
    segments.push_back({{"clip", s.clip},
                        {"name", clips[s.clip].name},
                        {"path", clips[s.clip].path},
                        {"first", s.first},
                        {"last", s.last}});
  for (const CompositionTransition& t : d.composition.transitions) {
    ordered_json x = {{"candidate_row", t.candidate_row},
                      {"src_clip", t.src_clip},
                      {"src_frame", t.src_frame},
                      {"dst_clip", t.dst_clip},
                      {"dst_frame", t.dst_frame},
                      {"theta", t.theta},
                      {"x0", t.x0},
                      {"z0", t.z0},
                      {"score", nullptr}};
    if (std::isfinite(t.score)) x["score"] = t.score;
    transitions.push_back(std::move(x));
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
                        {"blend", d.blend.window}}},
                      {"fps", 30},
                      {"frames", frames},
                      {"seconds", frames / 30.0},
                      {"segments", std::move(segments)},
                      {"transitions", std::move(transitions)},
                      {"stats",
                       {{"transitions", d.composition.transitions.size()},
                        {"recent_skips", d.stats.recent_skips},
                        {"early_takes", d.stats.early_takes},
                        {"recent_fallbacks", d.stats.recent_fallbacks},
                        {"same_clip_fallbacks", d.stats.same_clip_fallbacks},
                        {"graph_edges", d.graph.transitions_kept},
                        {"graph_scc_frames", d.graph.frames_kept},
                        {"graph_total_frames", d.graph.frames_total}}}};
  out["params"]["beam_width"] = o.beam_width;
  if (!d.example.empty()) out["example"] = d.example;
  if (!d.stats.example_frames.empty()) out["stats"]["example_frames"] = d.stats.example_frames;
  if (!d.stats.guide_scores.empty()) out["stats"]["guide_scores"] = d.stats.guide_scores;
  if (o.kind == PolicyKind::global) out["stats"]["total_drift"] = d.stats.total_drift;
  return out;
}

int bake_and_save(const AnalysedLibrary& library, const Composition& composition,
                  const std::string& path, const BakeOutputOptions& options) {
  Result<Clip> baked = bake_composition(composition, library.motions, options.blend, options.name);
  if (!baked) {
    std::fprintf(stderr, "%s: %s\n", library.path.c_str(), baked.error().message.c_str());
    return 1;
  }
  // The same writer as the desktop program's export (core/io/clip_export).
  ClipExportOptions out;
  out.frames.fps = options.fps;
  out.mesh = options.mesh;
  out.units_per_metre = options.units_per_metre;
  if (Status saved = save_clip_file(*baked, path, out); !saved) {
    std::fprintf(stderr, "%s\n", saved.error().message.c_str());
    return 1;
  }
  return 0;
}

int store_in_project(const std::string& path, const AnalysedLibrary& library,
                     const SynthDescription& d, const std::string& name) {
  namespace fs = std::filesystem;
  Project project;
  if (fs::exists(path)) {
    Result<Project> loaded = load_project(path);
    if (!loaded) {
      std::fprintf(stderr, "%s (not overwritten)\n", loaded.error().message.c_str());
      return 1;
    }
    project = std::move(*loaded);
  }
  const AnalysisRecipe& recipe = library.analysis.recipe;
  project.library.clear();
  for (const std::string& input : recipe.inputs)
    project.library.push_back(fs::absolute(input).lexically_normal().string());
  project.analysis = fs::absolute(library.path).lexically_normal().string();
  project.joint_map = recipe.overrides;
  project.graph = d.params;
  project.policy = d.policy;
  project.policy.guide = nullptr;  // the project keeps options, not the guide
  project.example = d.example.empty() ? "" : fs::absolute(d.example).lexically_normal().string();
  project.blend = d.blend;
  ProjectComposition* entry = project.find(name);
  if (!entry) {
    project.compositions.push_back({name, {}, {}, {}});
    entry = &project.compositions.back();
  } else {
    // As CompositionEditor::set: the replaced state becomes an undo step.
    entry->history.push_back(entry->composition);
    entry->redo.clear();
  }
  entry->composition = d.composition;
  if (Status saved = save_project(project, path); !saved) {
    std::fprintf(stderr, "%s\n", saved.error().message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace ks::cli
