// kinesphere-cli export: a named composition of a project file, baked with the project's blend
// window on the library's motions and written as glTF 2.0 binary or BVH. The clip indices of a
// composition are those of the project's analysis, so the command needs the .ksa: --library
// LIB.ksa when given, else the project's "analysis" path. The cache must be fresh and its clips
// readable (the motion is read again from the BVH files).

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/args.h"
#include "app/cli/composition_output.h"
#include "app/cli/graph_options.h"
#include "core/io/project_file.h"

namespace ks::cli {

namespace {

constexpr const char* kUsage =
    "kinesphere-cli export: usage: export PROJECT.json [--composition NAME] -o OUT.glb|OUT.bvh "
    "[--library LIB.ksa] [--no-mesh] [--fps X] [--units-per-metre U]\n"
    "  the analysis is --library, else the project's \"analysis\"; --composition may be left out "
    "when the project has one\n";

}  // namespace

int export_command(const Args& args) {
  auto parsed = parse_args("export", args, {"--no-mesh"},
                           {"-o", "--composition", "--library", "--fps", "--units-per-metre"});
  if (!parsed) return 2;
  const auto output = parsed->get("-o");
  if (parsed->positional.size() != 1 || !output) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const OutputFormat format = output_format(*output);
  if (format != OutputFormat::glb && format != OutputFormat::bvh) {
    std::fprintf(stderr, "kinesphere-cli export: %s: the output must end in .glb or .bvh\n",
                 output->c_str());
    return 2;
  }
  if (format == OutputFormat::bvh && parsed->has("--no-mesh")) {
    std::fprintf(stderr, "kinesphere-cli export: --no-mesh is for .glb\n");
    return 2;
  }
  if (format == OutputFormat::glb && parsed->get("--units-per-metre")) {
    std::fprintf(stderr, "kinesphere-cli export: --units-per-metre is for .bvh\n");
    return 2;
  }
  BakeOutputOptions options;
  options.mesh = !parsed->has("--no-mesh");
  auto positive = [&](const std::string& option, double& value) {
    auto text = parsed->get(option);
    if (!text) return true;
    if (!parse_number("export", option, *text, value)) return false;
    if (value > 0) return true;
    std::fprintf(stderr, "kinesphere-cli export: %s must be positive\n", option.c_str());
    return false;
  };
  if (!positive("--fps", options.fps) || !positive("--units-per-metre", options.units_per_metre))
    return 2;

  const std::string& project_path = parsed->positional[0];
  Result<Project> project = load_project(project_path);
  if (!project) {
    std::fprintf(stderr, "%s\n", project.error().message.c_str());
    return 1;
  }
  const ProjectComposition* entry = nullptr;
  if (auto name = parsed->get("--composition")) {
    entry = project->find(*name);
  } else if (project->compositions.size() == 1) {
    entry = &project->compositions[0];
  }
  if (!entry) {
    std::string names;
    for (const ProjectComposition& c : project->compositions)
      names += (names.empty() ? "" : ", ") + c.name;
    std::fprintf(stderr, "%s: %s (compositions: %s)\n", project_path.c_str(),
                 parsed->get("--composition")
                     ? ("no composition named \"" + *parsed->get("--composition") + "\"").c_str()
                     : "give --composition NAME",
                 names.empty() ? "none" : names.c_str());
    return 1;
  }
  std::string analysis = parsed->get("--library").value_or(project->analysis);
  if (analysis.empty()) {
    std::fprintf(stderr,
                 "%s: the project names no analysis: give --library LIB.ksa (kinesphere-cli "
                 "analyze makes one)\n",
                 project_path.c_str());
    return 1;
  }
  auto library = open_library_reporting(analysis);
  if (!library) return 1;
  // A composition indexes the clips of the analysis it was made with.
  if (!project->library.empty()) {
    std::vector<std::string> inputs;
    for (const std::string& i : library->analysis.recipe.inputs)
      inputs.push_back(std::filesystem::absolute(i).lexically_normal().string());
    if (inputs != project->library)
      std::fprintf(stderr,
                   "warning: %s was analysed from other inputs than %s's library; clip indices "
                   "may not match\n",
                   analysis.c_str(), project_path.c_str());
  }
  if (Status valid = validate_composition(entry->composition, library->frame_counts); !valid) {
    std::fprintf(stderr, "%s: composition \"%s\" does not fit %s: %s\n", project_path.c_str(),
                 entry->name.c_str(), analysis.c_str(), valid.error().message.c_str());
    return 1;
  }
  if (entry->composition.empty()) {
    std::fprintf(stderr, "%s: composition \"%s\" is empty\n", project_path.c_str(),
                 entry->name.c_str());
    return 1;
  }
  options.blend = project->blend;
  options.name = entry->name;
  if (int code = bake_and_save(*library, entry->composition, *output, options); code != 0)
    return code;
  std::printf("%s: composition \"%s\", %zu segments, %lld frames at 30 fps\n", output->c_str(),
              entry->name.c_str(), entry->composition.segments.size(),
              static_cast<long long>(entry->composition.frame_count()));
  return 0;
}

}  // namespace ks::cli
