#include "app/cli/composition_output.h"

#include <algorithm>
#include <cctype>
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

Status bake_and_save(const AnalysedLibrary& library, const Composition& composition,
                     const std::string& path, const BakeOutputOptions& options) {
  Result<Clip> baked = bake_composition(composition, library.motions, options.blend, options.name);
  if (!baked) return Error{library.path + ": " + baked.error().message};
  // The same writer as the desktop program's export (core/io/clip_export).
  ClipExportOptions out;
  out.frames.fps = options.fps;
  out.mesh = options.mesh;
  out.units_per_metre = options.units_per_metre;
  return save_clip_file(*baked, path, out);
}

Status store_in_project(const std::string& path, const AnalysedLibrary& library,
                        const SynthDescription& d, const std::string& name) {
  namespace fs = std::filesystem;
  Project project;
  std::error_code ec;  // a path the system refuses (a name too long) is not there: saving says why
  if (fs::exists(path, ec)) {
    Result<Project> loaded = load_project(path);
    if (!loaded) return Error{loaded.error().message + " (not overwritten)"};
    project = std::move(*loaded);
  }
  const AnalysisRecipe& recipe = library.analysis.recipe;
  project.library.clear();
  for (const std::string& input : recipe.inputs)
    project.library.push_back(fs::absolute(input).lexically_normal().string());
  project.analysis = fs::absolute(library.path).lexically_normal().string();
  project.joint_map = recipe.overrides;
  project.mirror = recipe.mirror;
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
  return save_project(project, path);
}

}  // namespace ks::cli
